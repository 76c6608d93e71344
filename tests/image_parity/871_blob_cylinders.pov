// Blob cylinders (a body and two hemispherical ends each) and components with transforms of
// their own: a sphere scaled unevenly becomes an ellipsoid, a cylinder is turned and moved.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0, 0> angle 45 }
light_source { <5, 8, -6> color rgb 1 }
plane { y, -1.5 pigment { rgb <0.4, 0.4, 0.35> } }
blob {
  threshold 0.5
  cylinder { <-2, 0, 0>, <2, 0, 0>, 0.8, 1 }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.8, 1 rotate 30 * y translate 0.3 * y }
  sphere { <0, 0.9, 0>, 1, 1.5 scale <1.6, 0.7, 1> }
  sphere { <2, 0, 0>, 0.9, -2 }
  pigment { rgb <0.2, 0.5, 0.9> }
  finish { phong 0.6 }
  scale 0.9
}
