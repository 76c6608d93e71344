// Cylinder camera 2: horizontal axis, one viewpoint.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 location <0, 1.5, -2> look_at <0, 1, 2> right 4/3*x angle 120 }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.8, 0.8, 0.8> rgb <0.2, 0.3, 0.4> } }
sphere { <0, 1, 2>, 1 pigment { rgb <1, 0.3, 0.2> } finish { phong 0.5 } }
sphere { <-2.5, 0.7, 0.5>, 0.7 pigment { rgb <0.2, 0.8, 0.3> } }
sphere { <2.5, 0.7, 0.5>, 0.7 pigment { rgb <0.3, 0.4, 1> } }
box { <-1, 0, -4>, <1, 0.5, -3> pigment { rgb <1, 1, 0.2> } }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.9, 0.9, 1>] [1 rgb <0.2, 0.3, 0.8>] } } }
