// A warp of a pattern of textures: it acts on the pattern's point, where the entries are read
// too (the wood entry is bent with the map). A texture_map with turbulence, a checker of
// textures with a repeat warp, a transform after the warp.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare A = texture { pigment { wood color_map { [0 rgb <1, 0.6, 0.2>] [1 rgb <0.4, 0.2, 0>] } scale 0.1 } }
#declare B = texture { pigment { rgb <0.1, 0.3, 1> } finish { phong 0.8 } }
plane { y, 0 texture { checker texture { A } texture { B }
                       warp { repeat x * 1.5 flip x } scale 0.5 rotate y * 20 } }
sphere { <0, 1, 0.5>, 1
  texture { gradient y texture_map { [0.3 A] [0.7 B] } warp { turbulence 0.6 } scale 0.8 } }
