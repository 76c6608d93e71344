// normal { granite }: a pattern without a normal of its own, through the generic path.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { granite 0.4 scale 2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.8, 0.8> } normal { granite 0.6 }
  finish { phong 0.6 } }
