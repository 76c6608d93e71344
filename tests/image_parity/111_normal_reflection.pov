// A bumpy mirror: the reflected ray leaves along the tilted normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.2, 0.3, 0.5> } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.2 } normal { bumps 0.5 scale 0.15 }
  finish { reflection 0.6 phong 0.8 } }
