// mesh2 faces with three texture indices: the corners' whole textures (pigment, finish,
// a pattern) mixed across each face by the point's barycentric weights, moved with the mesh;
// one face with a single index beside them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  texture_list { 3,
    texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.8 } },
    texture { pigment { rgb <0.1, 0.9, 0.3> } finish { ambient 0.3 } },
    texture { pigment { gradient y color_map { [0 rgb <0.2, 0.3, 1>] [1 rgb 1] } scale 0.5 } } }
  face_indices { 4, <0, 1, 4>, 0, 1, 2, <1, 2, 4>, 2, 0, 1, <2, 3, 4>, 1, <3, 0, 4>, 0, 2, 2 }
  rotate <0, 35, 0> translate <-1.2, 0, 0>
}
mesh2 {
  vertex_vectors { 4, <-1, 0, 0>, <1, 0, 0>, <1, 1.6, 0>, <-1, 1.6, 0> }
  texture_list { 3,
    texture { pigment { checker rgb 1 rgb 0 scale 0.25 } },
    texture { pigment { rgb <1, 0.8, 0.1> } },
    texture { pigment { rgb <0.5, 0.1, 0.8> } finish { diffuse 0.3 ambient 0.6 } } }
  face_indices { 2, <0, 1, 2>, 0, 1, 2, <0, 2, 3>, 0, 2, 1 }
  scale 0.9 rotate <0, -25, 0> translate <1.3, 0, 0.3>
}
