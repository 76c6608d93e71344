// mesh2 and mesh without uv_vectors under uv_mapping pigments: POV-Ray's (u, v) is (0, 0)
// there (the first colour of each map); smooth triangles beside a flat one.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -0.01 pigment { rgb 0.5 } }
mesh2 {
  vertex_vectors { 5, <-1, 0, -1>, <1, 0, -1>, <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  face_indices { 4, <0, 1, 4>, <1, 2, 4>, <2, 3, 4>, <3, 0, 4> }
  pigment { uv_mapping gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] } }
  rotate <0, 20, 0> translate <-1.3, 0, 0>
}
mesh {
  smooth_triangle { <-1, 0, -1>, <-1, 0.5, -1>, <1, 0, -1>, <1, 0.5, -1>, <0, 1.5, 0>, <0, 1, 0> }
  smooth_triangle { <1, 0, -1>, <1, 0.5, -1>, <1, 0, 1>, <1, 0.5, 1>, <0, 1.5, 0>, <0, 1, 0> }
  triangle { <1, 0, 1>, <-1, 0, 1>, <0, 1.5, 0> }
  pigment { uv_mapping gradient y color_map { [0 rgb <1,1,0>] [1 rgb <0,1,1>] } }
  rotate <0, -30, 0> translate <1.3, 0, 0>
}
