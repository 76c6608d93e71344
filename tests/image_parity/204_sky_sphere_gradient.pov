// A sky_sphere with a gradient pigment: a ray that misses every object takes the pigment's
// colour at its direction (a point on the unit sphere); a reflective sphere shows the sky in
// its reflection too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1.5, 0> angle 80 }
light_source { <-4, 8, -6> color rgb 1 }
sky_sphere {
  pigment {
    gradient y
    color_map { [0.0 rgb <0.9, 0.8, 0.6>] [0.3 rgb <0.3, 0.5, 0.9>] [1.0 rgb <0.05, 0.1, 0.4>] }
  }
}
plane { y, 0 pigment { checker rgb <0.8, 0.8, 0.8> rgb <0.2, 0.3, 0.2> } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.2 } finish { reflection 0.7 } }
