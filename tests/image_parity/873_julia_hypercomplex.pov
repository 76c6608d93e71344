// julia_fractal in the hypercomplex algebra: sqr, and cube (which POV-Ray iterates as z^2 too,
// with its normal unscaled), each with POV-Ray's distance estimate from its own normal
// (shadowless light: docs/shapes.md).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 60 }
light_source { <-5, 6, -8> color rgb 1 shadowless }
background { rgb <0.1, 0.1, 0.15> }
julia_fractal {
  <-0.745, 0, 0.113, 0.05>
  hypercomplex sqr
  max_iteration 9
  precision 20
  pigment { rgb <0.9, 0.5, 0.6> }
  finish { phong 0.5 }
  rotate <135, -30, 0>
  translate -1.6 * x
}
julia_fractal {
  <-0.5, 0.2, 0.1, 0>
  hypercomplex cube
  max_iteration 7
  precision 30
  slice <0, 0.3, 0, 1>, 0.1
  pigment { rgb <0.5, 0.7, 0.9> }
  finish { phong 0.5 }
  rotate <20, 40, 0>
  translate 1.6 * x
}
