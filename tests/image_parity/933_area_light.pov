// A rectangular area light, 5 x 5, without jitter: every grid point traced (POV-Ray's
// default adaptive 100), the soft shadow the average of the grid's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.3, 0> }
light_source { <0, 5, -1> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 }
light_source { <0, 6, -6> color rgb 0.15 shadowless }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 1, 0>, 0.6 pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.5 } }
box { <1, 0, -0.5>, <1.6, 1.6, 0.5> pigment { rgb <0.3, 0.5, 0.9> } }
