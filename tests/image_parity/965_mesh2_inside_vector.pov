// mesh2 with inside_vector is a solid: a closed cube of twelve faces in CSG, intersected with
// a sphere (the mesh's inside test keeps the sphere's surface within the cube).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 2.5, -4> look_at <0, 0, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -1.5 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
intersection {
  mesh2 {
    vertex_vectors { 8, <-1, -1, -1>, <1, -1, -1>, <1, 1, -1>, <-1, 1, -1>,
                        <-1, -1, 1>, <1, -1, 1>, <1, 1, 1>, <-1, 1, 1> }
    face_indices { 12, <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
                       <3, 2, 6>, <3, 6, 7>, <0, 3, 7>, <0, 7, 4>, <1, 5, 6>, <1, 6, 2> }
    inside_vector <0.3, 0.5, 0.8>
  }
  sphere { 0, 1.3 }
  pigment { rgb <0.9, 0.7, 0.4> } finish { phong 0.4 }
}
