// One-dimensional arrays: declaration, element assignment, dimension_size.
#version 3.7;
#declare A = array[5];
#for (I, 0, 4)
  #declare A[I] = I * I;
#end
#for (I, 0, 4)
  #debug concat("A[", str(I, 0, 0), "] = ", str(A[I], 0, 0), "\n")
#end
#debug concat("size ", str(dimension_size(A, 1), 0, 0), " dims ", str(dimensions(A), 0, 0), "\n")
#declare Sum = 0;
#for (I, 0, dimension_size(A, 1) - 1)
  #declare Sum = Sum + A[I];
#end
#debug concat("sum ", str(Sum, 0, 0), "\n")
#declare A[2] = A[1] + A[3];
#debug concat("A[2] ", str(A[2], 0, 0), "\n")
#declare A[4.7] = 99;
#debug concat("A[4] ", str(A[4], 0, 0), "\n")
