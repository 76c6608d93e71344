// A CSG's interior (here a material's: ior, fade_distance, fade_power, fade_color) reaches its
// parts that have none, as POV-Ray hands it down: glass spheres of a union and of a declared
// merge, tinted by their fade colour, and one part keeping an interior of its own.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 3, -5> look_at <0, 0.8, 0> }
light_source { <10, 10, -5> * 1000 color rgb 1.1 }
plane { y, 0 texture { pigment { checker rgb 1 rgb 0.6 } finish { ambient 0.15 diffuse 0.8 } } }
#declare M = material {
  texture { pigment { rgbf <1, 1, 1, 1> }
            finish { specular 0.6 roughness 0.002 ambient 0 diffuse 0.1 reflection { 0.1, 1.0 fresnel on } conserve_energy } }
  interior { ior 1.5 fade_distance 1 fade_power 2 fade_color <0.35, 0.42, 0.85> } }
union {
  sphere { <-1.3, 0.7, 0>, 0.7 }
  sphere { <0, 0.7, 0>, 0.7 interior { ior 1.3 fade_distance 0.5 fade_power 1 fade_color <0.9, 0.3, 0.2> } }
  material { M }
}
#declare Glass = merge { sphere { <1.3, 0.7, 0>, 0.7 } }
object { Glass material { M } }
