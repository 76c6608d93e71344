// Constant fog (fog_type 1) over a checkered plane and two spheres: the fog's colour replaces
// the light of what is far, exp(-depth / distance); the background is fogged at its infinite
// distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.6> }
fog { distance 8 color rgb <0.7, 0.75, 0.8> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.3, 0.2> } }
sphere { <-1, 1, 1>, 1 pigment { rgb <1, 0.2, 0.1> } finish { phong 0.6 } }
sphere { <2, 1, 8>, 1 pigment { rgb <0.2, 0.9, 0.3> } }
