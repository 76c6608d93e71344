// Sieve of Eratosthenes with an array of flags.
#version 3.7;
#declare N = 100;
#declare P = array[N + 1];
#for (I, 0, N) #declare P[I] = 1; #end
#declare P[0] = 0;
#declare P[1] = 0;
#for (I, 2, N)
  #if (P[I])
    #declare J = I * I;
    #while (J <= N)
      #declare P[J] = 0;
      #declare J = J + I;
    #end
  #end
#end
#declare Count = 0;
#for (I, 0, N)
  #if (P[I])
    #debug concat(str(I, 0, 0), " ")
    #declare Count = Count + 1;
  #end
#end
#debug concat("\ncount ", str(Count, 0, 0), "\n")
