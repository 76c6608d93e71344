// poly { 7, ... } with only sixth- and lower-order terms used by a rounded cube,
// x^6 + y^6 + z^6 + 0.6 x y z^4 = 1: the order's 120 coefficients and the Sturm solver.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 2, -3.5> look_at <0, 0, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -1.3 pigment { checker rgb 0.8 rgb <0.3, 0.4, 0.3> } }
poly { 7,
  < 0, 0, 0, 1, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0.6, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 1, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 1, 0, 0, 0, 0, 0, -1 >
  pigment { rgb <0.7, 0.4, 0.8> }
  finish { phong 0.5 }
  rotate <10, 30, 0>
}
