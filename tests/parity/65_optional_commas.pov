// Commas POV-Ray lets a scene leave out: between vector components, between array
// initialiser entries and between macro arguments, and one trailing a vector or initialiser.
#version 3.7;
#macro Show(V) #debug concat(vstr(5, V, ",", 0, 3), "\n") #end
#declare W = 4;
#declare P = <1, 2, 3>;
Show(<1 0 0>)
Show(<1 -1 0>)         // the sign joins the component before it: <0, 0>
Show(<1 +2 3 4 5>)
Show(<1 (2) 3>)
Show(<P.x P.y W>)
Show(<1, 2, 3,>)
Show(<0 W*2 -W 1>)
Show(<1 2 3> + <1 1 1>)
#declare S = array[3] {"a", "b" "c"};
#debug concat(S[0], S[1], S[2], "\n")
#declare F = array[4] {1 2, 3 4,};
#debug concat(str(F[0],0,0), str(F[1],0,0), str(F[2],0,0), str(F[3],0,0), "\n")
#declare V = array[2] {<1 2 3> <4 5 6>};
Show(V[1])
#macro Two(A, B) #debug concat(str(A, 0, 1), " ", str(B, 0, 1), "\n") #end
Two(1 2)
Two(3, -4)
