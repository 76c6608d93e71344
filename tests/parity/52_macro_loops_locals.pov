// Locals of a macro start afresh on every call, also when called from a loop.
#version 3.7;
#macro Digits(N)
  #local Count = 0;
  #local M = abs(N);
  #while (M >= 1)
    #local M = M / 10;
    #local Count = Count + 1;
  #end
  max(Count, 1)
#end
#for (I, 0, 6)
  #declare N = pow(10, I) - 1;
  #debug concat(str(N, 0, 0), " has ", str(Digits(N), 0, 0), " digits\n")
#end
#macro Join(Arr, Sep)
  #local Out = "";
  #for (I, 0, dimension_size(Arr, 1) - 1)
    #if (I > 0) #local Out = concat(Out, Sep); #end
    #local Out = concat(Out, Arr[I]);
  #end
  Out
#end
#declare Words = array[4] {"alpha", "beta", "gamma", "delta"};
#debug concat(Join(Words, ", "), "\n")
#debug concat(Join(Words, ""), "\n")
#declare One = array[1] {"solo"};
#debug concat("[", Join(One, "-"), "]\n")
