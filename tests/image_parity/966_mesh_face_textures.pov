// The textures of single faces: a mesh2's texture_list with one index per face (one face
// without, which takes the object's), and a mesh whose triangles carry their own textures,
// moved and turned with the object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  texture_list { 2, texture { pigment { rgb <1, 0.3, 0.2> } },
                    texture { pigment { gradient y color_map { [0 rgb <0.2, 0.4, 1>] [1 rgb 1] } } } }
  face_indices { 4, <0, 1, 4>, 0, <1, 2, 4>, 1, <2, 3, 4>, <3, 0, 4>, 1 }
  pigment { rgb <0.9, 0.9, 0.3> } rotate <0, 35, 0> translate <-1.3, 0, 0>
}
#declare Green = texture { pigment { rgb <0.3, 1, 0.4> } }
#declare Checks = texture { pigment { checker rgb 1 rgb 0 scale 0.2 } }
mesh {
  triangle { <-1, 0, -1>, <1, 0, -1>, <0, 1.5, 0> texture { Green } }
  triangle { <1, 0, -1>, <1, 0, 1>, <0, 1.5, 0> texture { Checks } }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  triangle { <-1, 0, 1>, <-1, 0, -1>, <0, 1.5, 0> }
  pigment { rgb <0.6, 0.4, 0.9> } rotate <0, -30, 0> scale 1.1 translate <1.3, 0, 0>
}
