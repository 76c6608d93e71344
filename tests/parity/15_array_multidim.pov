// Multi-dimensional arrays and their initialisers.
#version 3.7;
#declare M = array[2][3] {{1, 2, 3}, {4, 5, 6}};
#for (I, 0, dimension_size(M, 1) - 1)
  #for (J, 0, dimension_size(M, 2) - 1)
    #debug concat(str(M[I][J], 3, 0))
  #end
  #debug "\n"
#end
#debug concat("dims ", str(dimensions(M), 0, 0), " ", str(dimension_size(M, 1), 0, 0), "x",
              str(dimension_size(M, 2), 0, 0), "\n")
#declare C = array[2][2][2];
#for (I, 0, 1) #for (J, 0, 1) #for (K, 0, 1)
  #declare C[I][J][K] = 100*I + 10*J + K;
#end #end #end
#debug concat(str(C[1][0][1], 0, 0), " ", str(C[0][1][1], 0, 0), " ", str(C[1][1][0], 0, 0), "\n")
#debug concat(str(dimensions(C), 0, 0), "\n")
#declare T = array[3][3];
#for (I, 0, 2) #for (J, 0, 2)
  #declare T[I][J] = (I = J ? 1 : 0);
#end #end
#for (I, 0, 2)
  #debug concat(str(T[I][0], 0, 0), str(T[I][1], 0, 0), str(T[I][2], 0, 0), "\n")
#end
