// Building tables of numbers as strings.
#version 3.7;
#for (I, 1, 10)
  #debug concat(str(I, 3, 0), str(sqrt(I), 10, 4), str(I * I * I, 6, 0), str(1 / I, 9, 5), "\n")
#end
#declare S = "";
#for (I, 0, 15)
  #declare S = concat(S, substr("0123456789ABCDEF", I + 1, 1));
#end
#debug concat(S, "\n")
#macro Hex(N)
  #local Digits = "0123456789abcdef";
  #local Out = "";
  #local M = N;
  #while (M > 0)
    #local Out = concat(substr(Digits, mod(M, 16) + 1, 1), Out);
    #local M = floor(M / 16);
  #end
  Out
#end
#debug concat(Hex(255), " ", Hex(4096), " ", Hex(48879), "\n")
