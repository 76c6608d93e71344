// looks_like: the light drawn as an object at its position, which casts no shadow (the light
// shines out of it), moved with the light's transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 1, 0> }
light_source { <0, 0, 0> color rgb 1
  looks_like { sphere { 0, 0.3 pigment { rgb <1, 1, 0.6> } finish { ambient 1 diffuse 0 } } }
  translate <0.5, 2, 0> }
// The block's own modifiers apply after the move to the light: this one is centred at x 1.5.
light_source { <1, 0.5, -1> color rgb 0.3
  looks_like { sphere { 0, 0.2 } scale <1.5, 1, 1> pigment { rgb <0.6, 1, 0.6> }
    finish { ambient 1 diffuse 0 } } }
light_source { <0, 6, -6> color rgb 0.2 }
plane { y, 0 pigment { rgb 0.8 } }
box { <-1.5, 0, -0.2>, <-0.9, 1, 0.4> pigment { rgb <0.3, 0.5, 0.9> } }
