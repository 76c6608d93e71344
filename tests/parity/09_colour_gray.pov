// The .gray member (luminance weights of POV-Ray 3.7).
#version 3.7;
#declare C = rgb <0.1, 0.2, 0.3>;
#debug concat(str(C.gray, 0, 6), "\n")
#declare D = rgb 1;
#debug concat(str(D.gray, 0, 6), "\n")
#declare E = rgb <1, 0, 0>;
#declare G = rgb <0, 1, 0>;
#debug concat(str(E.gray, 0, 6), " ", str(G.gray, 0, 6), "\n")
