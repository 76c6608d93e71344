// A block keyword chosen by #if (shapes.inc's Round_Box, Round_Cylinder): #if (C) merge { #else union { #end ... }.
#include "shapes.inc"
#declare A = Round_Box(<-1,-1,-1>, <1,1,1>, 0.2, 1)
#declare B = Round_Box(<-1,-1,-1>, <1,1,1>, 0.2, 0)
#declare C = Round_Cylinder(<0,0,0>, <0,1,0>, 0.5, 0.1, 1)
#debug concat(vstr(3, min_extent(A), ",", 0, 3), " ", vstr(3, max_extent(B), ",", 0, 3), " ", vstr(3, max_extent(C), ",", 0, 3), "\n")
#macro Pick(M) #if (M) intersection { #else union { #end sphere { 0, 1 } sphere { x, 1 } } #end
#declare P1 = Pick(1)
#declare P0 = Pick(0)
#debug concat(vstr(3, min_extent(P1), ",", 0, 3), " ", vstr(3, min_extent(P0), ",", 0, 3), "\n")
