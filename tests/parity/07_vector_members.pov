// Dot access to vector components.
#version 3.7;
#declare P = <1, 2, 3>;
#declare Q = <1, 2, 3, 4>;
#declare R = <5, 6, 7, 8, 9>;
#declare W = <7, 8>;
#debug concat(str(P.x, 0, 1), " ", str(P.y, 0, 1), " ", str(P.z, 0, 1), "\n")
#debug concat(str(P.u, 0, 1), " ", str(P.v, 0, 1), "\n")
#debug concat(str(Q.t, 0, 1), "\n")
#debug concat(str(R.x + R.y + R.z + R.t, 0, 1), "\n")
#debug concat(str(W.u, 0, 1), " ", str(W.v, 0, 1), "\n")
#debug concat(str(P.x + P.y * P.z, 0, 2), "\n")
#declare S = P * 2;
#debug concat(str(S.z, 0, 1), "\n")
#debug concat(str((P + <10,20,30>).y, 0, 1), "\n")
