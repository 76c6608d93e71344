// Fake caustics: a shadow ray through a surface whose interior has caustics is brightened by
// each texture layer by 1 + |n . d|^caustics, n the surface's normal turned against the shadow
// ray and tilted by that layer's normal (here two layers, bumps and ripples).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 0, 1> }
light_source { <0, 30, 0> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } finish { ambient 0.1 diffuse 0.7 } }
box { <-3, 1.5, -2>, <3, 1.6, 3>
  texture { pigment { rgbf <0.8, 0.8, 1, 0.9> } normal { bumps 0.6 scale 0.4 } }
  texture { pigment { rgbt <1, 1, 1, 0.7> } normal { ripples 0.5 frequency 2 } }
  interior { ior 1.0 caustics 0.8 }
}
