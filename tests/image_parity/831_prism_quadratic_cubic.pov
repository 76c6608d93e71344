// A quadratic-spline and a cubic-spline prism side by side: the curved sides and their normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
prism {
  quadratic_spline 0, 1, 7,
  <0, -1>, <1, 0>, <0, 1>, <-1, 0.2>, <-0.3, -0.9>, <1, 0>, <0, 1>
  pigment { rgb <0.3, 0.7, 0.9> }
  finish { phong 0.6 }
  translate -1.3 * x
}
prism {
  cubic_spline 0, 0.7, 7,
  <-1, 0>, <0, -1>, <1, 0>, <0, 1.2>, <-1, 0.2>, <0, -1>, <1, 0>
  pigment { rgb <0.9, 0.4, 0.5> }
  finish { phong 0.6 }
  translate 1.3 * x
}
