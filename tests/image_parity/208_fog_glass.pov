// Fog and a glass sphere: the rays refracted into the sphere travel inside a solid (not
// hollow) object and are not fogged; the rays leaving it are, over their own length.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -3.5> look_at <0, 1.2, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
fog { distance 3 color rgb <0.2, 0.9, 0.3> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.2, 0.3> } }
sphere { <0, 1.2, 0>, 1.2 pigment { rgbf <1, 1, 1, 0.95> } interior { ior 1.3 } }
box { <-4, 0, 1.4>, <4, 3, 2> pigment { rgb <0.8, 0.3, 0.1> } }
