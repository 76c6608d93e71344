// An isosurface in a sphere container, open (no container surface), with a threshold and a
// torus function; a second one closed in a sphere that cuts it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb 0.7 } }
isosurface {
  function { pow(sqrt(x*x + z*z) - 0.7, 2) + y*y }
  threshold 0.06
  contained_by { sphere { 0, 1.1 } }
  open
  max_gradient 3
  pigment { rgb <0.9, 0.7, 0.2> }
  translate <-1.3, 0, 0>
}
isosurface {
  function { abs(x) + abs(y) + abs(z) - 1.2 }
  contained_by { sphere { 0, 0.95 } }
  max_gradient 1.8
  pigment { rgb <0.2, 0.5, 0.9> }
  rotate <20, 30, 0> translate <1.3, 0, 0>
}
