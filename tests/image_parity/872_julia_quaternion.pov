// julia_fractal in the quaternion algebra: sqr and cube, POV-Ray's distance-estimating march,
// its bisection and its normal (shadowless lights: see docs/shapes.md on self-shadowing).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4.2> look_at <0, 0, 0> angle 60 }
light_source { <-5, 6, -8> color rgb 1 shadowless }
background { rgb <0.1, 0.1, 0.15> }
julia_fractal {
  <-0.083, 0.0, -0.83, -0.025>
  quaternion sqr
  max_iteration 8
  precision 15
  pigment { rgb <0.9, 0.6, 0.3> }
  finish { phong 0.5 }
  translate -1.1 * x
}
julia_fractal {
  <-0.3, 0.2, 0.1, 0.1>
  quaternion cube
  max_iteration 6
  precision 15
  slice <0, 0, 1, 1>, 0.1
  pigment { rgb <0.3, 0.8, 0.5> }
  finish { phong 0.5 }
  rotate <30, 20, 0>
  translate 1.1 * x
}
