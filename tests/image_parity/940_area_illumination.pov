// area_illumination: the diffuse and highlights of an area light taken sample by sample from
// each grid point's own place (no jitter), over a grid's soft shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.5, 0> }
light_source { <0, 1.5, -1.5> color rgb 1 area_light <4, 0, 0>, <0, 4, 0>, 4, 4
  area_illumination }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 0.6, 0>, 0.6 pigment { rgb <0.9, 0.6, 0.2> } finish { phong 0.8 phong_size 20 } }
