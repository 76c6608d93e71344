// A conic-sweep Bezier prism (a rounded pyramid, apex down, cut at two heights) and an open
// linear prism seen from above: the conic sides, their normals, the caps and `open`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -4> look_at <0, 0.5, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
prism {
  conic_sweep bezier_spline 0.4, 1, 8,
  <-1, 0>, <-1, -1.5>, <1, -1.5>, <1, 0>, <1, 0>, <1, 1.5>, <-1, 1.5>, <-1, 0>
  pigment { rgb <0.5, 0.8, 0.3> }
  finish { phong 0.5 }
  scale <1.2, 1.5, 1.2>
  translate <-1.1, 0, 0>
}
prism {
  linear_spline 0, 1, 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> open
  pigment { rgb <0.9, 0.8, 0.3> }
  translate <0.8, 0, -0.5>
}
