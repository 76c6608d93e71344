// blob and julia_fractal through the scene queries: trace() points and normals and inside(),
// for sphere and cylinder components (negative strengths, their own transforms, the old
// component syntax) and for quaternion and hypercomplex fractals. Six decimals: POV-Ray's
// closed-form quartic leaves the last digits of a root a few 1e-9 off.
#macro Tr(B, O, D)
  #local N = <0,0,0>;
  #local P = trace(B, O, D, N);
  #debug concat("trace ", vstr(3, P, ",", 0, 6), " ", vstr(3, N, ",", 0, 6), "\n")
#end
#macro In(B, P)
  #debug concat("inside ", vstr(3, P, ",", 0, 2), " ", str(inside(B, P), 0, 0), "\n")
#end
#declare B1 = blob {
  threshold 0.6
  component 1.0, 1.0, <0.75, 0, 0>
  sphere { <-0.375, 0.65, 0>, 1, strength 1 }
  sphere { <-0.375, -0.65, 0>, 1, 1 scale <1.3, 1, 0.8> }
  sphere { <0, 0, -0.7>, 0.6, -1.5 }
  rotate 20 * y
}
#declare B2 = blob {
  threshold 0.5
  cylinder { <-2, 0, 0>, <2, 0, 0>, 0.8, 1 }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.8, 1 rotate 30 * y translate 0.3 * y }
  sphere { <2, 0, 0>, 0.9, -2 }
  scale 0.9 translate <0.1, 0.2, 0>
}
#macro Blob(B)
  Tr(B, <0, 0, -5>, <0, 0, 1>)
  Tr(B, <0.3, 0.2, -5>, <0, 0.05, 1>)
  Tr(B, <-4, 1, -3>, <1, -0.2, 0.7>)
  Tr(B, <5, 0.1, 0.2>, <-1, 0, 0>)
  Tr(B, <0.2, 6, 0.1>, <0, -1, 0.02>)
  Tr(B, <2.5, 3, -2>, <-0.6, -0.7, 0.4>)
  In(B, <0, 0, 0>) In(B, <0.75, 0.1, 0>) In(B, <0, 0, -0.6>) In(B, <1.8, 0, 0>)
  In(B, <0, 0.3, 1.5>) In(B, <3, 3, 3>)
#end
Blob(B1)
Blob(B2)
#declare J1 = julia_fractal { <-0.083, 0.0, -0.83, -0.025> quaternion sqr max_iteration 8
                              precision 15 }
#declare J2 = julia_fractal { <-0.745, 0, 0.113, 0.05> hypercomplex max_iteration 9 precision 20
                              rotate <135, -30, 0> }
#macro Julia(J)
  Tr(J, <0.01, 0.02, -5>, <0, 0, 1>)
  Tr(J, <0.3, 0.2, -5>, <0, 0.05, 1>)
  Tr(J, <-4, 1, -3>, <1, -0.2, 0.7>)
  In(J, <0, 0, 0>) In(J, <0.5, 0.1, 0>) In(J, <0, 0.9, 0.1>) In(J, <1.5, 0, 0>)
#end
Julia(J1)
Julia(J2)
