// prism of every spline type and both sweeps: extents, trace() points and normals (sides,
// caps, the conic sides, a sub-polygon's hole), inside().
// Five decimals: POV-Ray keeps boxes in single precision.
#macro Ext(L)
  #debug concat("extent ", vstr(3, min_extent(L), ",", 0, 5), " ", vstr(3, max_extent(L), ",", 0, 5), "\n")
#end
#macro Tr(L, O, D)
  #local N = <0,0,0>;
  #local P = trace(L, O, D, N);
  #debug concat("trace ", vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#end
#macro In(L, P)
  #debug concat("inside ", vstr(3, P, ",", 0, 2), " ", str(inside(L, P), 0, 0), "\n")
#end
#macro All(L)
  Ext(L)
  Tr(L, <-5, 0.5, 0.13>, <1, 0, 0>)
  Tr(L, <5, 0.6, 0.3>, <-1, 0.1, 0.05>)
  Tr(L, <-4, 3.7, -1.2>, <1, -0.9, 0.33>)
  Tr(L, <0.2, 10, 0.1>, <0, -1, 0>)
  Tr(L, <0.3, -10, 0.4>, <0, 1, 0>)
  Tr(L, <3, 0.7, 2.7>, <-1, 0.001, -1>)
  In(L, <0.1, 0.5, 0.1>) In(L, <0.5, 0.2, -0.3>) In(L, <1.3, 0.5, 0>) In(L, <0.2, -0.5, 0>)
  In(L, <0.6, 0.9, 0.6>) In(L, <-0.5, 0.5, 0.5>)
#end
All(prism { linear_spline 0, 1, 5, <-1,-1>, <1,-1.1>, <1.2,1>, <-1.05,1.3>, <-1,-1> })
All(prism { linear_spline 1, 0, 10, <-2.05,-2>, <2,-2.1>, <2.1,2>, <-2,2.2>, <-2.05,-2>,
            <-0.3,-0.3>, <0.3,-0.32>, <0.31,0.3>, <-0.3,0.33>, <-0.3,-0.3> })
All(prism { quadratic_spline 0, 1, 6, <-1,0>, <0,-1>, <1,0>, <0,1.5>, <-1,0.2>, <0,-1> })
All(prism { cubic_spline 0, 1, 7, <-1,0>, <0,-1>, <1,0>, <0,1.5>, <-1,0.2>, <0,-1>, <1,0> })
All(prism { bezier_spline 0, 1, 8, <-1,0>, <-1,-1.5>, <1,-1.5>, <1,0>, <1,0>, <1,2>, <-1,1>, <-1,0> })
All(prism { conic_sweep linear_spline 0.2, 1, 5, <-1,-1>, <1,-1.1>, <1.2,1>, <-1.05,1.3>, <-1,-1> })
All(prism { conic_sweep cubic_spline 0.3, 1.2, 7, <-1,0>, <0,-1>, <1,0>, <0,1.5>, <-1,0.2>, <0,-1>, <1,0> })
All(prism { linear_spline 0, 1, 5, <-1,-1>, <1,-1.1>, <1.2,1>, <-1.05,1.3>, <-1,-1> open
            rotate <10, 20, 30> translate <0.1, 0.2, 0.3> })
