// superellipsoid in CSG: its inside test and every crossing (a rounded box minus a round
// cylinder-shaped one), scaled unevenly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -4> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, -1.2 pigment { rgb 0.6 } }
difference {
  superellipsoid { <0.3, 0.3> }
  superellipsoid { <1, 0.1> scale <0.6, 0.6, 1.5> }
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.5 }
  scale <1.4, 1, 1>
  rotate <-20, 30, 0>
}
