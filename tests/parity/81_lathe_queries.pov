// lathe of every spline type: extents, trace() points and normals (along the axis too), inside().
// Six decimals: POV-Ray keeps boxes in single precision, and its Sturm solver leaves the last
// digits of near-double roots (horizontal rays) a few 1e-9 off (nsc's are the exact ones).
#macro ExtN(L, Digits)
  #debug concat("extent ", vstr(3, min_extent(L), ",", 0, Digits), " ", vstr(3, max_extent(L), ",", 0, Digits), "\n")
#end
#macro Ext(L) ExtN(L, 6) #end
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
  Tr(L, <5, 1.5, 0.2>, <-1, 0, 0>)
  Tr(L, <5, 0.5, 0.3>, <-1, 0.1, 0.05>)
  Tr(L, <-4, 3.7, -1>, <1, -0.9, 0.3>)
  Tr(L, <0.2, 10, 0.1>, <0, -1, 0>)
  Tr(L, <0.3, -10, 0.4>, <0, 1, 0>)
  Tr(L, <0, -10, 0>, <0, 1, 0>)
  Tr(L, <0.01, 10, 0>, <0.05, -1, 0.02>)
  Tr(L, <3, 2.2, 3>, <-1, 0.001, -1>)
  In(L, <0.5, 0.5, 0.1>) In(L, <0.3, 1.5, -0.2>) In(L, <0.1, 2.45, 0>) In(L, <1.3, 1, 0>)
  In(L, <0.2, -0.5, 0>) In(L, <0, 3.5, 0>)
#end
// a closed profile, counter-clockwise (normals out) and clockwise (normals in)
All(lathe { linear_spline 5, <0,0>, <1.5,0.2>, <1,2>, <0.4,3>, <0,3> })
All(lathe { 5, <0,3>, <0.4,3>, <1,2>, <1.5,0.2>, <0,0> })
All(lathe { quadratic_spline 6, <0.3,-1>, <0,0>, <1,0.3>, <1.2,1.2>, <0.5,2>, <0,3.1> sturm })
All(lathe { cubic_spline 7, <0,-1>, <0,0>, <1,0.1>, <1.2,1>, <0.5,2>, <0.8,3>, <0,4> })
All(lathe { cubic_spline 6, <0,0>, <1,0>, <1.2,1>, <0.5,2>, <0.8,3>, <0,4> })
All(lathe { bezier_spline 8, <0,0>, <1,0>, <1.5,1>, <1,2>, <1,2>, <0.5,2.5>, <0.8,3.5>, <0,4> })
// moved and turned: the box of the turned box, and world-space traces
#declare M = lathe { cubic_spline 7, <0,-1>, <0,0>, <1,0.1>, <1.2,1>, <0.5,2>, <0.8,3>, <0,4>
                     scale <1, 0.5, 2> rotate <20, 30, 0> translate <1, 2.1, 3> }
ExtN(M, 5)  // a turned box: POV-Ray's single-precision corners differ in the 7th digit
Tr(M, <6, 3, 3.2>, <-1, 0, 0>)
Tr(M, <1.1, 9, 3.1>, <0, -1, 0>)
Tr(M, <-3, 0, 0>, <4, 2.4, 3.1>)
Tr(M, <1, 2.1, 3>, <0.3, 1, 0.2>)
In(M, <1, 2.4, 3>) In(M, <1, 2.1, 3.7>) In(M, <3, 2, 3>)
// a wine glass (the manual's example): stem, bowl and foot
#declare G = lathe { cubic_spline 12, <0,-0.1>, <0,0>, <0.8,0.05>, <0.1,0.2>, <0.08,1.5>, <0.3,1.8>,
                     <0.7,2.6>, <0.75,3.4>, <0.7,3.3>, <0.6,2.5>, <0,2>, <0,1.9> }
All(G)
