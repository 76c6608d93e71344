// Macros that update vectors and array elements through parameters.
#version 3.7;
#macro Scale(V, F) #declare V = V * F; #end
#declare P = <1, 2, 3>;
Scale(P, 2)
#debug concat(vstr(3, P, ",", 0, 0), "\n")
#macro Push(Arr, Index, Value) #declare Arr[Index] = Value; #end
#declare Stack = array[3];
Push(Stack, 0, "a")
Push(Stack, 1, "b")
Push(Stack, 2, "c")
#debug concat(Stack[0], Stack[1], Stack[2], "\n")
#macro Accumulate(Total, Arr)
  #for (I, 0, dimension_size(Arr, 1) - 1)
    #declare Total = Total + Arr[I];
  #end
#end
#declare T = 0;
#declare Vals = array[4] {1, 10, 100, 1000};
Accumulate(T, Vals)
#debug concat(str(T, 0, 0), "\n")
#macro Makes() #declare Created = 77; #end
Makes()
#debug concat(str(Created, 0, 0), "\n")
