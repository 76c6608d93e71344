// ovus, sphere_sweep and mesh2: trace() points and normals, inside().
#macro Tr(L, O, D)
  #local N = <0,0,0>;
  #local P = trace(L, O, D, N);
  #debug concat("trace ", vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#end
#macro In(L, P)
  #debug concat("inside ", vstr(3, P, ",", 0, 2), " ", str(inside(L, P), 0, 0), "\n")
#end
#macro All(L)
  Tr(L, <-5, 0.5, 0.1>, <1, 0, 0>)
  Tr(L, <5, 0.6, 0.3>, <-1, 0.1, 0.05>)
  Tr(L, <-4, 3.7, -1.2>, <1, -0.9, 0.33>)
  Tr(L, <0.2, 10, 0.1>, <0, -1, 0>)
  Tr(L, <0.3, -10, 0.4>, <0, 1, 0>)
  Tr(L, <0, -10, 0>, <0, 1, 0>)
  Tr(L, <3, 1.1, 2.7>, <-1, 0.05, -1>)
  Tr(L, <0.1, 0.2, 0>, <0.3, 1, 0.2>)
  In(L, <0.1, 0.5, 0.1>) In(L, <0.5, 0.2, -0.3>) In(L, <1.3, 0.5, 0>) In(L, <0.2, -0.5, 0>)
  In(L, <0.6, 1.4, 0.6>) In(L, <0, 1.55, 0>)
#end
All(ovus { 1, 0.6 })
All(ovus { 0.6, 1 })
All(ovus { 0.8, 0.8 rotate 20*z })
All(sphere_sweep { linear_spline 3, <-1, 0, 0>, 0.5, <0.5, 0.8, 0.2>, 0.3, <1, 1.5, 0>, 0.6 })
All(sphere_sweep { linear_spline 2, <0, -1, 0>, 0.9, <0, 1, 0>, 0.2 })
All(mesh2 {
  vertex_vectors { 8, <-1, -1, -1>, <1, -1, -1>, <1, 1, -1>, <-1, 1, -1>,
                      <-1, -1, 1>, <1, -1, 1>, <1, 1, 1>, <-1, 1, 1> }
  face_indices { 12, <0, 1, 2>, <0, 2, 3>, <4, 6, 5>, <4, 7, 6>, <0, 4, 5>, <0, 5, 1>,
                     <3, 2, 6>, <3, 6, 7>, <0, 3, 7>, <0, 7, 4>, <1, 5, 6>, <1, 6, 2> }
  inside_vector <0.3, 0.5, 0.8>
  scale 0.9 rotate 10*y
})
