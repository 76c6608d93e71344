// #while loops: counting, nested, zero iterations, conditions with logic.
#version 3.7;
#declare I = 0;
#while (I < 5)
  #debug concat(str(I, 0, 0), " ")
  #declare I = I + 1;
#end
#debug "\n"
#declare I = 10;
#while (I < 5)
  #debug "never\n"
#end
#debug "skipped\n"
#declare I = 0;
#while (I < 3)
  #declare J = 0;
  #while (J <= I)
    #debug concat("(", str(I, 0, 0), ",", str(J, 0, 0), ")")
    #declare J = J + 1;
  #end
  #debug "\n"
  #declare I = I + 1;
#end
#declare N = 27;
#declare Steps = 0;
#while (N != 1)
  #if (mod(N, 2) = 0)
    #declare N = N / 2;
  #else
    #declare N = 3 * N + 1;
  #end
  #declare Steps = Steps + 1;
#end
#debug concat("collatz(27) steps ", str(Steps, 0, 0), "\n")
#declare X = 1;
#while (X < 1000 & X != 64)
  #declare X = X * 2;
#end
#debug concat("x ", str(X, 0, 0), "\n")
