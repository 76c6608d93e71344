// normal { quilted }: cushions in unit cubes, control0 and control1 (the plane clear of the
// cubes' faces, where a hit point a rounding off would fall into the cube below).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { quilted 0.8 translate 0.1 * y scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.6, 0.8> }
  normal { quilted 1 control0 0.2 control1 0.9 scale 0.25 } finish { phong 0.6 } }
