// The object's uv_mapping: its whole texture (pigment, normal, a second layer) is evaluated
// at the surface's (u, v, 0); transforms after it move the surface, not the texture in (u, v).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -0.01 pigment { rgb 0.6 } }
sphere { 0, 1 uv_mapping
  texture { pigment { checker rgb <1, 0.3, 0.2> rgb <0.2, 0.3, 0.9> scale <0.125, 0.25, 1> }
            finish { phong 0.5 } }
  scale 0.8 rotate <20, 30, 0> translate <-1.6, 0.8, 0> }
torus { 0.7, 0.25 uv_mapping
  texture { pigment { gradient x color_map { [0 rgb <1, 1, 0.2>] [1 rgb <0.1, 0.6, 0.3>] } } }
  texture { pigment { checker rgbt <0, 0, 0, 1> rgbt <1, 1, 1, 0.4> scale 0.125 } }
  rotate <-60, 0, 0> translate <0.1, 0.8, 0> }
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.6, 0>, <-1, 1.6, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_mapping
  pigment { wood color_map { [0 rgb <0.9, 0.2, 0.6>] [1 rgb 1] } scale 0.2 translate <0.5, 0.5, 0> }
  normal { bumps 0.4 scale 0.1 }
  scale 0.8 rotate <0, -30, 0> translate <1.6, 0, 0.3> }
