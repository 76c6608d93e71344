// Two fogs with filter and transmit: a filtering fog tints what it lets through, a
// transmitting one always leaves at least its transmit of the light; the attenuations
// multiply and the fog colours add.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.8, 0.8, 0.8> }
fog { distance 10 color rgbf <1, 0.5, 0.2, 0.7> }
fog { distance 5 color rgbt <0.1, 0.2, 0.5, 0.4> }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.2, 0.2> } }
sphere { <0, 1, 2>, 1 pigment { rgb <0.2, 0.9, 0.2> } }
