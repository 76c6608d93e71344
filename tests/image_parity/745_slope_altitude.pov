// slope with altitude: the slope and the height along the altitude direction, weighted by the
// lengths of their vectors, each with its own range; slope point_at; an altitude alone (a
// zero slope vector).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare M = color_map { [0 rgb <0, 0, 0.6>] [0.3 rgb <0, 0.6, 0>] [0.6 rgb <0.8, 0.7, 0.3>] [1 rgb 1] }
plane { y, 0 pigment { slope { y, 0.5, 1 altitude <0, 0, 2>, -1, 6 } color_map { M } } }
sphere { <-1.3, 1, 0.5>, 1
  pigment { slope { <0, 2, 0>, 0, 1 altitude y, 0, 2 } color_map { M } } }
sphere { <1.3, 1, 0.5>, 1
  pigment { slope { point_at <3, 5, -4> } color_map { M } } }
box { <-0.5, 0, -1.5>, <0.5, 2, -0.5>
  pigment { slope { 0 altitude y } color_map { M } } }
