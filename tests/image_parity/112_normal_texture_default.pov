// normal { } inside texture { }, in #default, and moved with its object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#default { texture { normal { wrinkles 0.4 scale 0.3 } } }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <0, 0, 0>, 1
  texture { pigment { rgb <0.5, 0.9, 0.5> } normal { dents 1.5 scale 0.3 } finish { phong 0.5 } }
  rotate <30, 40, 0> translate <0, 1, 0> }
