// An isosurface of a sphere function in its default box container, a rippled one cut by the
// box (the container drawn where the function is inside it), one light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.3, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
isosurface {
  function { sqrt(x*x + y*y + z*z) - 0.9 }
  pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 }
  translate <-1.2, 0, 0>
}
isosurface {
  function { y - 0.2*sin(4*x)*cos(3*z) }
  contained_by { box { <-0.8, -1, -0.8>, <0.8, 0.3, 0.8> } }
  max_gradient 1.5
  pigment { rgb <0.3, 0.8, 0.3> } finish { phong 0.3 }
  rotate y*30 translate <1.2, 0, 0>
}
