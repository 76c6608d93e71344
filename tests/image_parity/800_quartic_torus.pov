// A quartic torus (major radius 1, minor 0.35) tilted over a checker floor: the quartic's
// closed form, its normal and its shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -0.6 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
quartic {
  < 1, 0, 0, 0, 2, 0, 0, 2, 0, -2.245,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 2, 0, 1.755, 0, 0, 0, 0,
    1, 0, -2.245, 0, 0.77000625 >
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.6 }
  rotate <-50, 20, 0>
  translate <0, 0.3, 0>
}
