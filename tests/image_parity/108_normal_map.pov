// normal { ... normal_map { } }: normals blended by a pattern's value, one declared.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Ripply = normal { ripples 0.6 scale 0.3 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> }
  normal { gradient x normal_map { [0 bumps 0.8 scale 0.2] [0.5 Ripply] [1 granite 0.3] }
           scale 2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.6, 0.8, 0.9> }
  normal { checker normal { bumps 1 scale 0.1 } normal { wrinkles 0.8 scale 0.2 } scale 0.5 }
  finish { phong 0.6 } }
