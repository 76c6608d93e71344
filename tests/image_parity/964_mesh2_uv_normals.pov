// mesh2 with normal_vectors and normal_indices (smooth), uv_vectors and uv_indices read by a
// uv_mapping pigment, and one without normals (flat); a quad pyramid of four faces each.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -0.01 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
#declare Pyramid = mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  normal_vectors { 5, <-1, 0.5, -1>, <1, 0.5, -1>, <1, 0.5, 1>, <-1, 0.5, 1>, <0, 1, 0> }
  uv_vectors { 3, <0, 0>, <1, 0>, <0.5, 1> }
  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  normal_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  uv_indices { 4, <0, 1, 2>, <0, 1, 2>, <0, 1, 2>, <0, 1, 2> }
}
object { Pyramid
  pigment { uv_mapping checker rgb <1, 0.8, 0.3> rgb <0.3, 0.2, 0.6> scale 0.25 }
  finish { phong 0.5 } rotate <0, 20, 0> translate <-1.3, 0, 0> }
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  pigment { rgb <0.6, 0.9, 0.6> } rotate <0, -30, 0> translate <1.3, 0, 0>
}
