// normal { facets }: a sphere cut into flat faces (the normal snapped to random points), and a
// plane whose facets are laid in space (coords) with the Manhattan-like metric.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb <0.8, 0.8, 0.7> } normal { facets coords 0.6 size 0.3 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.6, 0.8, 0.9> } normal { facets size 0.15 }
  finish { phong 0.6 } }
