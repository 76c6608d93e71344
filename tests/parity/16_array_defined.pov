// defined() on array elements, and arrays passed to macros.
#version 3.7;
#declare A = array[4];
#declare A[1] = 7;
#for (I, 0, 3)
  #if (defined(A[I]))
    #debug concat(str(I, 0, 0), ":set\n")
  #else
    #debug concat(str(I, 0, 0), ":unset\n")
  #end
#end
#macro Total(Arr)
  #local S = 0;
  #local I = 0;
  #while (I < dimension_size(Arr, 1))
    #local S = S + Arr[I];
    #local I = I + 1;
  #end
  S
#end
#declare B = array[5] {1, 2, 3, 4, 5};
#debug concat("total ", str(Total(B), 0, 0), "\n")
#macro Fill(Arr, Value)
  #local I = 0;
  #while (I < dimension_size(Arr, 1))
    #declare Arr[I] = Value + I;
    #local I = I + 1;
  #end
#end
Fill(B, 10)
#debug concat("after fill ", str(B[0], 0, 0), " ", str(B[4], 0, 0), "\n")
