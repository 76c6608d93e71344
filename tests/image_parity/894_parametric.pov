// A parametric torus (functions of u and v) with its bounds precomputed, in its container.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -9> look_at <0, 0.2, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb 0.7 } }
parametric {
  function { cos(u)*(0.8 + 0.25*cos(v)) }
  function { 0.25*sin(v) }
  function { sin(u)*(0.8 + 0.25*cos(v)) }
  <0, 0>, <2*pi, 2*pi>
  contained_by { box { <-1.1, -0.3, -1.1>, <1.1, 0.3, 1.1> } }
  max_gradient 1.2
  accuracy 0.01
  precompute 14, x, y, z
  pigment { rgb <0.9, 0.5, 0.2> }
  rotate x*-30 translate <0, 0.2, 0>
}
