// no_image: a sphere the camera does not see, but its mirror image and shadow show;
// no_reflection: a box the camera sees, with its shadow, absent from the mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb <0.4, 0.5, 0.4> } }
box { <-3, 0, 1.5>, <3, 3, 1.7> pigment { rgb 0.2 } finish { reflection 0.8 } }
sphere { <-1, 1, 0>, 0.8 no_image pigment { rgb <1, 0.3, 0.2> } }
box { <0.5, 0.2, -0.5>, <1.7, 1.4, 0.5> rotate y * 30 no_reflection pigment { rgb <0.3, 0.5, 1> } }
union {
  sphere { <0.4, 2.4, 0>, 0.3 }
  sphere { <-0.4, 2.4, 0>, 0.3 }
  no_image
  pigment { rgb <1, 1, 0.2> }
}
