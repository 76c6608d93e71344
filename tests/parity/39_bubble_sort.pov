// Bubble sort of a float array through a macro working on the array by reference.
#version 3.7;
#declare Data = array[10] {5.5, 3, 9, -1, 0, 7.25, 2, 8, -4, 6};
#macro Sort(A)
  #local N = dimension_size(A, 1);
  #local I = 0;
  #while (I < N - 1)
    #local J = 0;
    #while (J < N - 1 - I)
      #if (A[J] > A[J + 1])
        #local T = A[J];
        #declare A[J] = A[J + 1];
        #declare A[J + 1] = T;
      #end
      #local J = J + 1;
    #end
    #local I = I + 1;
  #end
#end
Sort(Data)
#for (I, 0, 9)
  #debug str(Data[I], 0, 2)
  #if (I < 9) #debug "," #end
#end
#debug "\n"
