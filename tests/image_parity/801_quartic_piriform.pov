// shapesq.inc's Piriform (4x^4 - 4x^3 + y^2 + z^2 = 0, a bounded quartic) scaled, turned and
// moved: the transformed quartic and its highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0, 1.5, -3> look_at <0, 0.2, 0> }
light_source { <2, 4, -3> color rgb 1 }
plane { y, -0.5 pigment { rgb <0.3, 0.35, 0.4> } }
object { Piriform
  pigment { rgb <0.5, 0.1, 0.15> }
  finish { phong 1 phong_size 50 ambient 0.2 diffuse 0.8 }
  rotate <0, 0, 90>
  scale 1.6
  translate <0, -0.45, 0>
}
