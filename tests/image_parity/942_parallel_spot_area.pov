// parallel on a spotlight (its rays all along the axis: the cone is always full, as POV-Ray
// computes it) and on an area light (each sample's rays from the sample toward point_at).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <-3, 6, -1> color rgb 0.7 spotlight parallel point_at <-1, 0, 0> radius 5
  falloff 10 }
light_source { <3, 6, -1> color rgb 0.7 parallel point_at <1, 0, 0>
  area_light <2, 0, 0>, <0, 0, 2>, 4, 4 adaptive 1 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <-1.2, 0.8, 0>, 0.6 pigment { rgb <0.9, 0.6, 0.2> } }
box { <0.8, 0, -0.4>, <1.6, 1.4, 0.4> pigment { rgb <0.3, 0.5, 0.9> } }
