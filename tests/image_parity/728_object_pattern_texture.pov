// The object pattern of textures and of normals: inside a box turned on a plane one texture
// (its own finish), outside another; on a sphere, bumps inside a smaller sphere and a flat
// normal outside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0
  texture { object { box { <-1, -1, -1>, <1, 1, 1> rotate 30 * y }
                     texture { pigment { rgb <0.3, 0.4, 0.7> } finish { ambient 0.2 diffuse 0.6 } },
                     texture { pigment { rgb <0.9, 0.6, 0.2> } finish { ambient 0.5 diffuse 0.4 } } } } }
sphere { <1.5, 0.7, 0.5>, 0.7
  pigment { rgb <0.8, 0.8, 0.75> }
  normal { object { sphere { <1.5, 1.4, 0.5>, 0.5 } normal { bumps 0 }, normal { bumps 0.8 scale 0.1 } } }
  finish { phong 0.5 } }
