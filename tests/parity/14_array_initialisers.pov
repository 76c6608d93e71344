// Array initialisers for floats, vectors and strings.
#version 3.7;
#declare F = array[4] {1.5, 2.5, -3, 4};
#declare V = array[3] {<1,2,3>, <4,5,6>, x};
#declare S = array[3] {"one", "two", "three"};
#for (I, 0, 3)
  #debug concat(str(F[I], 0, 2), " ")
#end
#debug "\n"
#for (I, 0, 2)
  #debug concat(vstr(3, V[I], ",", 0, 0), " ")
#end
#debug "\n"
#for (I, 0, 2)
  #debug concat(S[I], "(", str(strlen(S[I]), 0, 0), ") ")
#end
#debug "\n"
#debug concat(str(V[1].y, 0, 1), "\n")
#declare N = array[2] {array[2] {1, 2}, array[2] {3, 4}};
#debug concat(str(N[1][0], 0, 0), "\n")
