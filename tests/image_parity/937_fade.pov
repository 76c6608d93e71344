// fade_distance and fade_power: 2 / (1 + (d / fade_distance)^fade_power), on a point light
// and a spotlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -8> look_at <0, 0, 0> }
light_source { <-2, 1, 0> color rgb 2 fade_distance 1.5 fade_power 2 }
light_source { <3, 3, 1> color rgb <1, 0.8, 0.6> spotlight point_at <2, 0, 0> radius 20
  falloff 40 fade_distance 2 fade_power 1 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 0.5, 0>, 0.5 pigment { rgb 1 } }
