// normal { ripples }: rings around the ten wave sources, with frequency and phase.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.5, 0.7, 0.9> } normal { ripples 0.8 frequency 3 phase 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.8, 0.5> } normal { ripples 0.5 scale 0.5 }
  finish { phong 0.6 } }
