// A grid of vectors in a 2-D array, with sums by row and column.
#version 3.7;
#declare Rows = 3;
#declare Cols = 4;
#declare G = array[Rows][Cols];
#for (R, 0, Rows - 1)
  #for (C, 0, Cols - 1)
    #declare G[R][C] = <R, C, R * C>;
  #end
#end
#for (R, 0, dimension_size(G, 1) - 1)
  #declare S = <0, 0, 0>;
  #for (C, 0, dimension_size(G, 2) - 1)
    #declare S = S + G[R][C];
  #end
  #debug concat("row ", str(R, 0, 0), " <", vstr(3, S, ",", 0, 0), ">\n")
#end
#debug concat(str(G[2][3].z, 0, 0), " ", str(G[1][2].y, 0, 0), "\n")
#declare Names = array[2][2] {{"a", "b"}, {"c", "d"}};
#debug concat(Names[0][1], Names[1][0], "\n")
