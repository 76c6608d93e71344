// A camera inside an object that is not hollow sees no fog (POV-Ray starts its rays inside the
// objects around the camera): a room box around the camera, the fog left out of the image.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 1, 0> }
light_source { <-2, 4, -3> color rgb 1 }
fog { distance 3 color rgb <0.9, 0.8, 0.7> }
box { <-5, 0, -5>, <5, 5, 5> pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } }
sphere { <0, 1, 1>, 1 pigment { rgb <1, 0.4, 0.2> } finish { phong 0.5 } }
