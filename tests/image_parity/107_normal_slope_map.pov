// normal { gradient ... slope_map { } }: the generic path shaped by a slope_map, and marble
// with its turbulence and accuracy.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> }
  normal { gradient x 2 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.7, 0.4> }
  normal { marble 0.5 turbulence 0.4 accuracy 0.01 scale 0.5 } finish { phong 0.6 } }
