// A cylinder light: parallel light along its axis within radius, a cubic fall to falloff,
// shadows cast along the axis, nothing behind the light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0, 0> }
light_source { <1, 6, -2> color rgb 1.3 cylinder point_at <0, 0, 0.5>
  radius 1.2 falloff 2 tightness 2 }
light_source { <-4, 8, -6> color rgb 0.2 }
plane { y, 0 pigment { rgb 0.8 } }
sphere { <0, 0.7, 0.3>, 0.5 pigment { rgb <0.3, 0.8, 0.4> } finish { specular 0.5 } }
