// A closed vase-like surface of revolution and an open one: the cubic r^2 profile, its caps,
// its normals and an open top seen into.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
sor {
  7, <0, -0.2>, <0.6, 0>, <0.8, 0.4>, <0.4, 0.9>, <0.5, 1.4>, <0.7, 1.8>, <0.5, 2>
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.6 }
  translate -1 * x
}
sor {
  5, <0.2, -0.5>, <0.8, 0>, <0.5, 0.6>, <0.9, 1.2>, <1.2, 1.6>
  open
  pigment { rgb <0.3, 0.7, 0.9> }
  finish { phong 0.6 }
  translate 1.2 * x
}
