// A blob of sphere components: the old `component` syntax, a negative strength carving a
// dent, and a threshold: POV-Ray's density quartic, its intervals along the ray and its normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 50 }
light_source { <-4, 6, -5> color rgb 1 }
plane { y, -1.3 pigment { rgb <0.3, 0.35, 0.4> } }
blob {
  threshold 0.55
  component 1.0, 1.0, <0.75, 0, 0>
  sphere { <-0.375, 0.65, 0>, 1, strength 1 }
  sphere { <-0.375, -0.65, 0>, 1, 1 }
  sphere { <0, 0, -0.8>, 0.7, -1.5 }
  pigment { rgb <0.8, 0.2, 0.1> }
  finish { phong 0.8 }
  rotate 20 * y
}
