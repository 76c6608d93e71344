// The inside of a clipped object is inside its clips too (POV-Ray's Inside_Object): an
// intersection whose first part is a clipped sphere keeps the box's faces only within the
// clip; a difference cuts a clipped box out of a sphere; a union is clipped as a whole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, 0 pigment { rgb <0.5, 0.6, 0.7> } }
intersection {
  sphere { 0, 1 clipped_by { plane { y, 0.3 } } }
  box { -0.7, 0.7 }
  pigment { rgb <1, 0.5, 0.1> }
  translate <-2.2, 1, 0>
}
difference {
  sphere { 0, 1 }
  box { <-0.6, -0.6, -2>, <0.6, 0.6, 0.3> clipped_by { sphere { <0, 0, -1>, 1.2 } } }
  pigment { rgb <0.2, 0.7, 1> }
  translate <0, 1, 0>
}
union {
  sphere { <-0.4, 0, 0>, 0.6 }
  sphere { <0.4, 0, 0>, 0.6 }
  clipped_by { box { <-2, -0.3, -2>, <2, 2, 2> } }
  pigment { rgb <0.6, 1, 0.4> }
  translate <2.2, 0.8, 0>
}
