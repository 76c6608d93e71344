// A linear-spline prism with two sub-polygons (a frame with a hole) standing on a checker
// floor: the sides, the caps, the even-odd hole and the shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
prism {
  linear_spline 0, 0.8, 10,
  <-1.5, -1>, <1.5, -1>, <1.5, 1>, <-1.5, 1>, <-1.5, -1>,
  <-0.7, -0.5>, <0.7, -0.5>, <0.7, 0.5>, <-0.7, 0.5>, <-0.7, -0.5>
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.6 }
  rotate 20 * y
}
