// A spotlight's cone: full light within radius, POV-Ray's cubic spline to falloff, tightness
// darkening toward the edge; a second spotlight with its defaults (30, 45).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> }
light_source { <-2, 5, -1> color rgb 1.2 spotlight point_at <-1, 0, 0>
  radius 12 falloff 25 tightness 8 }
light_source { <3, 6, 0> color rgb <0.6, 0.7, 1> spotlight point_at <2, 0, 1> }
light_source { <0, 8, -8> color rgb 0.15 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0.5, 0.6, 0.5>, 0.6 pigment { rgb <1, 0.5, 0.3> } finish { phong 0.6 } }
