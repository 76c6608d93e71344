// orient: the area light's grid turned to face each lit point (a square of the first axis's
// length), here on a light whose own axes are edge-on to the wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 1.5, 0> }
light_source { <0, 2, -4> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 circular orient }
light_source { <0, 6, -6> color rgb 0.15 shadowless }
plane { z, 1 pigment { rgb 0.8 } }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <0, 1.5, -0.5>, 0.5 pigment { rgb <0.3, 0.8, 0.4> } }
