// Layered textures: a patterned layer with transparent parts over an opaque one, each lit
// with its own finish and filtered by the layers above; the shadow through a sphere whose
// layers both filter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0.6, 0> }
light_source { <-3, 6, -4> color rgb 1 }
#declare Layered = texture { pigment { rgb <0.8, 0.3, 0.1> } finish { phong 0.6 } }
                   texture { pigment { bozo color_map { [0.4 rgbt <1, 1, 1, 1>] [0.6 rgbt <0, 0.3, 0.9, 0.2>] }
                                       scale 0.2 }
                             finish { diffuse 0.9 ambient 0.2 } }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1, 1, 0>, 0.9 texture { Layered } }
sphere { <1.2, 1, 0.5>, 0.8
  texture { pigment { rgbf <1, 0.2, 0.2, 0.7> } }
  texture { pigment { gradient y color_map { [0.5 rgbt <1, 1, 1, 1>] [0.5 rgbf <0.2, 0.2, 1, 0.6>] } scale 0.3 } }
}
