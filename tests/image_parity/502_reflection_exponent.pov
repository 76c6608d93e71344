// reflection_exponent: the reflected light raised to 1 / exponent, brightening dim reflections.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.6, 0.1, 0.1> rgb <0.05, 0.1, 0.3> } }
sphere { <0, 1, 0>, 1
  pigment { rgb <0.1, 0.1, 0.1> }
  finish { reflection 0.6 reflection_exponent 2.5 }
}
