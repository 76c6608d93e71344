// Vector expressions combining functions, dot access and promotion.
#version 3.7;
#macro V3(L, A) #debug concat(L, " <", vstr(3, A, ", ", 0, 4), ">\n") #end
#declare A = <1, 2, 3>;
#declare B = <-2, 0.5, 4>;
V3("A+B*2", A + B * 2)
V3("(A+B)*2", (A + B) * 2)
V3("A*B.x", A * B.x)
V3("vnormalize(A)*vlength(B)", vnormalize(A) * vlength(B))
#debug concat(str(vdot(A, B) / (vlength(A) * vlength(B)), 0, 6), "\n")
#declare N = vcross(A, B);
#debug concat(str(vdot(N, A), 0, 6), " ", str(vdot(N, B), 0, 6), "\n")
V3("rotated sum", vrotate(A, <0, 90, 0>) + vrotate(B, <90, 0, 0>))
V3("abs components", <abs(B.x), abs(B.y), abs(B.z)>)
V3("min max", <min(A.x, B.x), max(A.y, B.y), min(A.z, B.z, 0)>)
#declare P = <0, 0, 0>;
#for (I, 1, 4)
  #declare P = P + vrotate(x, <0, 0, 90 * I>);
#end
#debug concat("length of the sum of four rotations ", str(vlength(P), 0, 4), "\n")
