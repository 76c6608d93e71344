// spline { } of the four kinds, inside and outside their times, with another type, copied and extended.
#macro Show(S, T) #debug concat(str(T, 0, 2), ": ", vstr(3, S(T), ",", 0, 4), "\n") #end
#declare L = spline { linear_spline 0, <0,0,0> 1, <1,2,0> 3, <2,0,1> 2, <5,5,5> }
#declare Q = spline { quadratic_spline 0, <0,0,0>, 1, <1,2,0>, 2, <5,5,5>, 3, <2,0,1> }
#declare C = spline { cubic_spline -1, <0,0,0>, 0, <0,1,0>, 1, <1,2,0>, 2, <5,5,5>, 3, <2,0,1>, 4, <0,0,0> }
#declare N = spline { natural_spline 0, <0,0,0>, 1, <1,2,0>, 2, <5,5,5>, 3, <2,0,1> }
#for (T, -0.5, 4.5, 0.75)
  Show(L, T) Show(Q, T) Show(C, T) Show(N, T)
#end
#declare P = L(1.5, cubic_spline);
#debug concat(vstr(3, P, ",", 0, 4), "\n")
#declare P = C(1.5, natural_spline);
#debug concat(vstr(3, P, ",", 0, 4), "\n")
#declare L2 = spline { L 1, <9,9,9> 4, <1,1,1> }
Show(L2, 1) Show(L2, 3.5)
#declare Two = spline { cubic_spline 0, <1,1,1> 1, <3,3,3> }
Show(Two, 0.2)
#declare One = spline { 0, <1,2,3> }
Show(One, 7)
#declare F2 = spline { linear_spline 0, <1,2>, 1, <3,4> }
#debug concat(vstr(2, F2(0.5), ",", 0, 3), "\n")
#declare Q2 = spline { quadratic_spline 0, <0,0,0>, 1, <1,2,3> }
Show(Q2, 0.25)
#declare F = function { spline { linear_spline 0, <0,0,0> 1, <2,4,6> } }
#debug concat(vstr(3, F(0.25), ",", 0, 3), "\n")
