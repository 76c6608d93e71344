// Warps in a normal: POV-Ray warps the centre point once and samples the pattern around it
// unwarped; a special normal (bumps) takes its warps too; a transform after a warp turns the
// normal as the point.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.8 }
  normal { gradient x, 1 warp { turbulence 0.5 } scale 0.3 } finish { phong 0.8 } }
sphere { <-1.2, 1, 0.5>, 0.9 pigment { rgb <1, 0.6, 0.3> }
  normal { bumps 1 scale 0.2 warp { repeat x * 0.4 flip x } scale <1, 2, 1> } finish { phong 0.8 } }
sphere { <1.2, 1, 0.5>, 0.9 pigment { rgb <0.3, 0.6, 1> }
  normal { onion 1 warp { spherical } scale 0.3 rotate z * 30 } finish { phong 0.8 } }
