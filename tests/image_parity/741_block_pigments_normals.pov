// Block patterns of pigments and of normals beyond checker: square and triangular pigment
// lists (a missing entry is the default pigment), cubic and square normal lists, whole
// (POV-Ray 3.7 crashes on a block list with a normal missing).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0
  pigment { square pigment { rgb <1, 0.3, 0.2> } pigment { bozo scale 0.2 }
            pigment { gradient z } scale 0.7 }
  normal { square normal { bumps 0.6 scale 0.1 } normal { gradient x, 0.5 }
           normal { granite 0.4 } normal { leopard 0.5 scale 0.05 } scale 0.7 }
  finish { phong 0.6 } }
box { <-2.5, 0, 0>, <-1.2, 1.3, 1.3>
  pigment { triangular pigment { rgb 1 } pigment { rgb <0, 0, 1> } pigment { rgb <0, 1, 0> }
            pigment { rgb <1, 1, 0> } pigment { rgb <1, 0, 1> } pigment { wood scale 0.1 }
            scale 0.3 rotate x*90 } }
sphere { <1.2, 0.8, 0.5>, 0.8 pigment { rgb <0.8, 0.6, 0.4> }
  normal { cubic normal { ripples 1 scale 0.1 } normal { dents 1 scale 0.2 }
           normal { waves 1 scale 0.1 } normal { wrinkles 1 scale 0.2 }
           normal { bumps 0.5 scale 0.1 } normal { gradient y, 0.5 scale 0.2 } }
  finish { phong 0.9 } }
