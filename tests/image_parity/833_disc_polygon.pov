// A disc with a hole, tilted, and a polygon of two sub-polygons (a star-like outline with a
// square hole): their planes, the ring, the even-odd fill and their shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.7, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
disc {
  <-1.3, 1, 0>, <0.3, 1, -0.6>, 1, 0.4
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.5 }
}
polygon {
  13,
  <0, 0, 0>, <2, 0, 0>, <2.2, 1, 0>, <1, 2, 0>, <-0.2, 1, 0>, <0, 0, 0>,
  <0.6, 0.5, 0>, <1.4, 0.5, 0>, <1.4, 1.2, 0>, <0.6, 1.2, 0>, <0.6, 0.5, 0>,
  <0.3, 0.2, 0>, <0.5, 0.3, 0>
  pigment { rgb <0.3, 0.6, 0.9> }
  rotate <-20, -25, 0>
  translate <0.3, 0.2, 0>
}
