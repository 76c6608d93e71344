// no_shadow on a CSG reaches its parts; inverse on a clipped CSG turns the CSG inside out
// but not its clip.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> }
light_source { <-3, 7, -3> color rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
union {
  sphere { <-2, 1, 0>, 0.7 }
  box { <-2.5, 0, -0.2>, <-1.5, 0.3, 0.2> }
  no_shadow
  pigment { rgb <1, 0.4, 0.3> }
}
difference {
  box { -0.8, 0.8 }
  sphere { 0, 1 }
  no_shadow
  pigment { rgb <0.4, 1, 0.4> }
  translate <0, 0.8, 0>
}
intersection {
  sphere { 0, 0.8 }
  plane { y, 0 }
  inverse
  clipped_by { box { -1, 1 } }
  pigment { rgb <0.4, 0.6, 1> }
  translate <2, 1, 0>
}
