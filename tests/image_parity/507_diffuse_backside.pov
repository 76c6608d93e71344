// diffuse A, B: a thin surface lit from behind shows B of the light coming through.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 1, 0> }
light_source { <1, 3, 4> color rgb 1 }
plane { y, 0 pigment { rgb 0.5 } }
union {
  triangle { <-2, 0.2, 0>, <2, 0.2, 0>, <2, 2.5, 0> }
  triangle { <-2, 0.2, 0>, <2, 2.5, 0>, <-2, 2.5, 0> }
  pigment { rgb <1, 0.8, 0.3> }
  finish { ambient 0.05 diffuse 0.6, 0.5 }
}
