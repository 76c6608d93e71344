// A scaled object: its bumps scale with it (depth and width alike).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { bumps 0.5 scale 0.05 } scale 4 }
sphere { <0, 0.25, 0>, 0.25 pigment { rgb <0.9, 0.4, 0.3> } normal { bumps 0.8 scale 0.05 }
  finish { phong 0.6 } scale <4, 4, 4> }
