// A parallel light: every ray along position -> point_at, shadows that do not spread.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <3, 5, -2> color rgb 1 parallel point_at <0, 0, 0> }
light_source { <-3, 6, -6> color rgb 0.2 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 1, 0>, 0.7 pigment { rgb <0.9, 0.4, 0.4> } finish { phong 0.4 } }
box { <-2.5, 0, 0.5>, <-1.8, 1.5, 1.2> pigment { rgb <0.4, 0.5, 0.9> } }
