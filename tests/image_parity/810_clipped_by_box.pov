// clipped_by: a sphere kept inside a box and a cylinder kept outside a sphere (an inverse
// clip): the cut surfaces show their insides, lit through the opening.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.6, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
sphere { <-1.2, 1, 0>, 1
  clipped_by { box { <-2.5, 0, -0.3>, <0, 1.6, 2> } }
  pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 }
}
cylinder { <1.2, 0, 0>, <1.2, 1.8, 0>, 0.8
  clipped_by { sphere { <1.2, 1.8, -0.6>, 0.9 inverse } }
  pigment { rgb <0.3, 0.8, 0.3> }
}
