// poly { 2, ... }: a sphere as a second-order poly, carved out of a box (difference: the
// poly's inside test, inverted).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2, 2.5, -3.5> look_at <0, 0, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -1 pigment { rgb <0.4, 0.45, 0.5> } }
difference {
  box { -1, 1 }
  poly { 2, < 1, 0, 0, 0, 1, 0, 0, 1, 0, -1.4 > }
  pigment { rgb <0.9, 0.8, 0.3> }
  finish { phong 0.3 }
  rotate <0, 20, 0>
}
