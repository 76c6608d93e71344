// irid { amount thickness turbulence }: the film thickness varied by POV-Ray's turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.4 } }
sphere { <0, 1, 0>, 1
  pigment { rgb 0.5 }
  finish { irid { 0.5 thickness 0.6 turbulence 0.7 } }
}
