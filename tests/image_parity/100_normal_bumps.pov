// normal { bumps }: POV-Ray's vector noise tilting a sphere and a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { bumps 0.6 scale 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.3> } normal { bumps 0.8 scale 0.2 }
  finish { phong 0.6 } }
