// isosurface: extents (its container's box), trace() points and normals where POV-Ray's root
// search puts them (the subdivision to accuracy, the container drawn where the function is
// inside it, open), inside() (the function below its threshold, within the container).
#include "functions.inc"
#macro Ext(L)
  #debug concat("extent ", vstr(3, min_extent(L), ",", 0, 5), " ", vstr(3, max_extent(L), ",", 0, 5), "\n")
#end
#macro Tr(L, O, D)
  #local N = <0,0,0>;
  #local P = trace(L, O, D, N);
  #debug concat("trace ", vstr(3, P, ",", 0, 4), " ", vstr(3, N, ",", 0, 4), "\n")
#end
#macro In(L, P)
  #debug concat("inside ", vstr(3, P, ",", 0, 2), " ", str(inside(L, P), 0, 0), "\n")
#end
#macro All(L)
  Ext(L)
  Tr(L, <5, 0.1, 0.2>, <-1, 0, 0>)
  Tr(L, <3.1, 2.05, -4.03>, <-0.6, -0.4, 0.8>)
  Tr(L, <0.3, 10, 0.1>, <0, -1, 0>)
  Tr(L, <-0.5, 0.2, -6>, <0, 0, 1>)
  Tr(L, <2, 2, 2>, <-1, -1, -1>)
  Tr(L, <0, 0, 0>, <0.3, 0.2, 1>)
  In(L, <0, 0, 0>) In(L, <0.5, 0.2, 0.1>) In(L, <0.95, 0, 0>) In(L, <0, 1.5, 0>)
#end
All(isosurface { function { sqrt(x*x + y*y + z*z) - 0.8 } })
All(isosurface { function { x*x + y*y + z*z - 0.6 } max_gradient 2.5 accuracy 0.0001 })
All(isosurface { function { x + 0.3*sin(4*y) } contained_by { box { <-1, -1, -1>, <1, 0.5, 1> } } })
All(isosurface { function { x + 0.3*sin(4*y) } contained_by { box { -1, 1 } } open })
All(isosurface { function { f_torus(x, y, z, 0.7, 0.25) } contained_by { sphere { 0, 1 } }
                 threshold 0.05 })
All(isosurface { function { y - 0.1*f_noise3d(4*x, 0, 4*z) } max_gradient 2 open })
All(isosurface { function { abs(x) + abs(y) + abs(z) - 1 } contained_by { sphere { <0, 0.1, 0>, 0.9 } }
                 scale <1, 2, 1> rotate <10, 20, 30> translate <0.2, 0, 0> })
