// An isosurface displaced by a pattern function (function { pattern { } }) and by an
// internal function of functions.inc, both run by the function interpreter while rendering.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <-3, 6, -4> color rgb 1 }
#declare Bumps = function { pattern { bumps scale 0.3 } }
isosurface {
  function { f_sphere(x, y, z, 0.9) - Bumps(x, y, z)*0.2 }
  max_gradient 3
  pigment { rgb <0.8, 0.5, 0.3> }
  translate <-1.2, 0, 0>
}
isosurface {
  function { f_torus(x, y, z, 0.7, 0.25) }
  contained_by { box { -1, 1 } }
  pigment { rgb <0.4, 0.6, 0.9> }
  rotate x*-40 translate <1.2, 0, 0>
}
