// material { texture interior } and interior_texture: through the mostly transparent front of
// a sphere its back is seen from inside, in the interior texture; the shadow ray leaving the
// sphere crosses the interior texture too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.8, 0> }
light_source { <-3, 6, -4> color rgb 1 }
#declare M = material {
  texture { pigment { rgbt <0.2, 0.5, 0.9, 0.7> } finish { phong 0.5 } }
  interior { ior 1 }
}
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 } }
sphere { <0, 1, 0>, 1
  material { M }
  interior_texture { pigment { gradient y color_map { [0 rgbf <0.9, 0.6, 0.1, 0.5>] [1 rgb <0.9, 0.1, 0.1>] } scale 0.5 } }
}
