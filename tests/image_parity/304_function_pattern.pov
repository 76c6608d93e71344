// The function pattern in pigments: an expression on the floor, a declared function with a
// noise internal on the sphere, each through a colour map.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Ring = function (a, b, c) { sin(sqrt(a * a + c * c) * 4) * 0.5 + 0.5 + f_noise3d(a, b, c) * 0.2 }
plane { y, 0 pigment { function { abs(x) * 0.4 + z * z * 0.1 } color_map { [0 rgb <0.9, 0.9, 0.7>] [0.5 rgb <0.3, 0.5, 0.8>] [1 rgb <0.1, 0.1, 0.2>] } } }
sphere { <0, 1, 0>, 1
  pigment { function { Ring(x, y, z) } color_map { [0 rgb <0.8, 0.2, 0.1>] [1 rgb <1, 0.9, 0.5>] } scale 0.5 }
  finish { phong 0.5 }
}
