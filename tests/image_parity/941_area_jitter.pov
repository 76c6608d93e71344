// A jittered circular, oriented area light with adaptive 1: nsc's jitter is a hash of the lit
// point, POV-Ray's a random stream, so the penumbra's noise differs pixel by pixel but agrees
// in the mean (about 0.7 % of pixels beyond 4/255, mean difference 0.1/255).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.3, 0> }
light_source { <0, 5, -1> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 6, 6 jitter adaptive 1 orient circular }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 1, 0>, 0.6 pigment { rgb <0.9, 0.6, 0.2> } }
