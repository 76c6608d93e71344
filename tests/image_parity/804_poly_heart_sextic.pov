// A sextic, poly { 6, ... }: the heart surface (x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3
// - 9/80 y^2 z^3 = 0, solved by Sturm sequences (POV-Ray's only solver above degree 4).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -3.5> look_at <0, 0, 0> }
light_source { <-2, 4, -4> color rgb 1 }
plane { y, -1.3 pigment { checker rgb 0.85 rgb <0.5, 0.3, 0.3> } }
poly { 6,
  < 1, 0, 0, 0, 6.75, 0, 0, 3, 0, -3,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    15.1875, 0, 0, 13.5, 0, -13.5, 0, 0, 0, 0,
    3, -1, -6, 0, 3, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 11.390625, 0, 0, 15.1875,
    0, -15.1875, 0, 0, 0, 0, 6.75, -0.1125, -13.5, 0,
    6.75, 0, 0, 0, 0, 0, 0, 1, 0, -3,
    0, 3, 0, -1 >
  pigment { rgb <0.85, 0.1, 0.15> }
  finish { phong 0.7 }
  rotate <-90, 0, 0>
  rotate <0, 20, 0>
}
