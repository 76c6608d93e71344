// A circular area light: the square grid mapped onto a disc.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0.3, 0> }
light_source { <0, 4, 0> color rgb 1 area_light <4, 0, 0>, <0, 0, 4>, 6, 6 circular }
light_source { <0, 6, -6> color rgb 0.15 shadowless }
plane { y, 0 pigment { rgb 0.8 } }
box { <-0.4, 0, -0.4>, <0.4, 1.8, 0.4> pigment { rgb <0.9, 0.3, 0.3> } }
