// normal { wrinkles }: ten octaves of vector noise.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { wrinkles 0.7 scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.7, 0.9, 0.6> } normal { wrinkles 1 scale 0.3 }
  finish { phong 0.6 } }
