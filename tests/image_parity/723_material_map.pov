// material_map: each texel's red code (0, 1, 2 in a linear PPM) picks one of three textures
// for that square of a box face (planar map, no interpolation); the textures keep their own
// finishes and pigments, one a pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> right 1.33 * x up y }
light_source { <-3, 2, -4> color rgb 1 }
box { <0, 0, 0>, <1, 1, 0.1>
  texture { material_map { ppm "mat4.ppm"
      texture { pigment { rgb <0.9, 0.2, 0.1> } finish { ambient 1 diffuse 0 } }
      texture { pigment { checker rgb <0.1, 0.3, 0.9>, rgb 1 scale 0.05 } finish { ambient 1 diffuse 0 } }
      texture { pigment { rgb <0.2, 0.8, 0.3> } finish { ambient 0.1 diffuse 0.8 } } } } }
