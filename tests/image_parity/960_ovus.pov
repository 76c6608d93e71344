// POV-Ray's ovus: two eggs (the bottom sphere larger, then the top one), a third cut by a
// box (its inside test in CSG), lit so the joins of spheres and spindle show.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.7, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
ovus { 1, 0.6 pigment { rgb <1, 0.8, 0.5> } finish { phong 0.6 } translate <-2, -0.2, 0> }
ovus { 0.5, 0.9 pigment { rgb <0.5, 0.8, 1> } finish { phong 0.6 } rotate <0, 0, -20> }
difference {
  ovus { 0.8, 0.7 }
  box { <0, -2, -2>, <2, 0.9, 0> }
  pigment { rgb <0.6, 1, 0.5> }
  rotate <0, 30, 0> translate <2, -0.2, 0.5>
}
