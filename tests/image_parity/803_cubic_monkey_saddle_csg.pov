// shapesq.inc's Monkey_Saddle (z = x^3 - 3xy^2, a cubic written as a quartic) cut by a box:
// the unbounded surface's inside test in an intersection.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0, 3, -4> look_at <0, 0, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, -1.2 pigment { rgb <0.6, 0.6, 0.55> } }
intersection {
  object { Monkey_Saddle }
  box { <-1, -1, -1>, <1, 1, 1> }
  pigment { rgb <0.3, 0.8, 0.4> }
  finish { phong 0.4 }
  rotate <-90, 0, 0>
  rotate <0, 25, 0>
}
