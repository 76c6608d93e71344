// double_illuminate: thin objects lit from behind show the light on the side facing the
// camera (as if lit from the front), beside the same objects without it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1, 0> }
light_source { <0, 3, 6> color rgb 1 }
light_source { <-6, 4, -5> color rgb 0.3 shadowless }
plane { y, 0 pigment { rgb 0.5 } }
triangle { <-2.5, 0.2, 0>, <-0.5, 0.2, 0>, <-1.5, 2, 0> double_illuminate pigment { rgb <1, 0.6, 0.3> } }
triangle { <0.5, 0.2, 0>, <2.5, 0.2, 0>, <1.5, 2, 0> pigment { rgb <1, 0.6, 0.3> } }
union {
  triangle { <-0.4, 2.1, 0>, <0.4, 2.1, 0>, <0, 2.8, 0> }
  triangle { <-0.4, 0.2, 0>, <0.4, 0.2, 0>, <0, 0.9, 0> }
  double_illuminate
  pigment { rgb <0.4, 0.8, 1> }
}
