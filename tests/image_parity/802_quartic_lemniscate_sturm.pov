// shapesq.inc's Lemniscate (x^4 - x^2 + y^2 + z^2 = 0: two lobes meeting at a singular
// point) with sturm, the Sturm-sequence solver.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "shapes.inc"
#include "shapesq.inc"
camera { location <0, 1, -3> look_at <0, 0, 0> }
light_source { <-2, 4, -3> color rgb 1 }
plane { y, -0.8 pigment { checker rgb 0.9 rgb 0.4 scale 0.5 } }
quartic { Lemniscate sturm
  pigment { rgb <0.2, 0.5, 0.9> }
  finish { phong 0.5 }
  scale 1.5
  rotate <0, 30, 10>
}
