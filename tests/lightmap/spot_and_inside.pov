// Shadow-ray seed maps on POV-Ray's teapot.inc: a spotlight whose cone meets one cube face, and
// a point light inside the teapot (every face drawn, boxes straddling the face planes).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Teapot_Texture = texture { pigment { color rgb <0.7, 0.12, 0.06> } finish { phong 0.6 } };
#declare Teapot_Orientation = <-90, 0, 0>;
#include "teapot.inc"
camera { location <0, 5, -9> look_at <0, 1.2, 0> right x*image_width/image_height angle 45 }
light_source { <-6, 12, -8> color rgb 1 spotlight point_at <0, 1, 0> radius 10 falloff 20 }
light_source { <1, 1.6, -0.5> color rgb 0.5 }
plane { y, 0 pigment { color rgb 0.7 } }
