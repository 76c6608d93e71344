// Fog on secondary rays: a mirror's reflected rays are fogged over their own length, then
// the mirror's colour is fogged over the camera ray's.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
fog { distance 9 color rgb <0.75, 0.7, 0.65> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.2, 0.3> } }
sphere { <0, 1, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.8 } }
sphere { <-2, 0.6, -3>, 0.6 pigment { rgb <0.9, 0.3, 0.1> } }
