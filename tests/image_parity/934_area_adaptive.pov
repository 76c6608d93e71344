// An area light of 9 x 9 with adaptive 0 and 1: only the quarters whose corners differ are
// split further (POV-Ray's subdivision, its averages of averages).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> }
light_source { <-1.5, 5, -1> color rgb 0.6 area_light <3, 0, 0>, <0, 3, 0>, 9, 9 adaptive 0 }
light_source { <1.5, 5, -1> color rgb 0.6 area_light <3, 0, 0>, <0, 0, 3>, 9, 9 adaptive 1 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1.2, 0.8, 0>, 0.6 pigment { rgb <0.9, 0.6, 0.2> } }
box { <0.8, 0, -0.4>, <1.6, 1.4, 0.4> rotate 20*y pigment { rgb <0.3, 0.5, 0.9> } }
