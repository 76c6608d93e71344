// A layered sky_sphere, transformed, with emission: the last pigment is outermost and shows
// the first one through its filter and transmit, then the background through what is left.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, 0> look_at <0, 0.4, 1> angle 100 }
background { rgb <0.5, 0, 0> }
sky_sphere {
  pigment { gradient y color_map { [0 rgbt <0.2, 0.4, 0.9, 0.3>] [1 rgb <0, 0.1, 0.5>] } }
  pigment {
    gradient x
    color_map { [0.0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.8, 0.6, 0.6>] [1.0 rgbt <1, 1, 1, 1>] }
    scale 0.5
  }
  emission rgb <1.2, 1.1, 1>
  rotate <0, 20, 10>
}
