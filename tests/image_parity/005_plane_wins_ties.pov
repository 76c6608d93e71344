// Where a bounded surface lies exactly on an unbounded one (a box face on a plane), POV-Ray shows
// the unbounded one: the plane hides the coplanar tops of both boxes.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.3, 5, -3> look_at <0, 0, 0> }
light_source { <0, 20, -10> color rgb 1 }
box { <-1, -1, -1>, <1, 0, 1> pigment { rgb <1, 0, 0> } }
plane { y, 0 pigment { rgb <0, 1, 0> } }
sphere { <2.5, 0, 0>, 1 pigment { rgb <0, 0, 1> } }
box { <2, -2, -1>, <3, 0, 0> pigment { rgb <1, 1, 0> } }
