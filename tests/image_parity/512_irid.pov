// irid { amount thickness }: thin-film interference colours on a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.4 } }
sphere { <0, 1, 0>, 1
  pigment { rgb 0.5 }
  finish { phong 0.5 irid { 0.4 thickness 0.4 } }
}
