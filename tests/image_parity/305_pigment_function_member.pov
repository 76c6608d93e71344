// A function pattern built on a pigment function's components (`F(x, y, z).red`, `.gray`),
// computed while the image renders, as the woods' gamma macros and functions.inc's f_hexagon
// are used.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Noisy = function { pigment { bozo color_map { [0 rgb <1, 0.2, 0>] [1 rgb <0.2, 0.4, 1>] }
                                      scale 0.4 } }
plane { y, 0
  pigment { function { f_hexagon(x * 2, y * 2, z * 2).gray * 0.6 + Noisy(x, y, z).red * 0.4 }
            color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <1, 0.9, 0.6>] } }
}
sphere { <0, 1, 0>, 1
  pigment { average pigment_map {
    [function { pow(Noisy(x, y, z).x, 2.2) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [function { pow(Noisy(x, y, z).y, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [function { pow(Noisy(x, y, z).z, 2.2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] } }
  finish { phong 0.5 }
}
