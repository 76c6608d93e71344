// Anti-aliasing method 2 (recursive), no jitter: corners shared between pixels, squares
// whose corners differ by 0.3 or more divided twice (+R3).
// options: +A0.3 +AM2 +R3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.1, 0.2, 0.4> } }
sphere { <-0.8, 0.8, 0>, 0.8 pigment { rgb <1, 0.3, 0.1> } finish { phong 0.5 } }
box { <0.3, 0, -0.5>, <1.3, 1.2, 0.5> rotate y*30 pigment { rgb <0.2, 0.8, 0.3> } }
