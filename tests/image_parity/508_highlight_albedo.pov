// phong albedo and specular albedo: the highlights scaled to their albedo.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.4 } }
sphere { <-1.1, 1, 0>, 1 pigment { rgb <0.6, 0.1, 0.1> } finish { phong albedo 0.05 phong_size 60 } }
sphere { <1.1, 1, 0>, 1 pigment { rgb <0.1, 0.1, 0.6> } finish { specular albedo 0.3 roughness 0.02 } }
