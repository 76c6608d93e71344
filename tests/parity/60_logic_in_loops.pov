// Conditions combining comparisons with & | ! in loops (truth tables).
#version 3.7;
#for (A, 0, 1)
  #for (B, 0, 1)
    #debug concat(str(A, 0, 0), str(B, 0, 0), " and:", str((A & B), 0, 0), " or:", str((A | B), 0, 0),
                  " nand:", str(!(A & B), 0, 0), " xor:", str(((A | B) & !(A & B)), 0, 0),
                  " demorgan:", str((!(A | B) = (!A & !B)), 0, 0), "\n")
  #end
#end
#declare N = 0;
#for (I, 1, 30)
  #if ((mod(I, 3) = 0 | mod(I, 5) = 0) & !(mod(I, 15) = 0))
    #declare N = N + 1;
  #end
#end
#debug concat("count ", str(N, 0, 0), "\n")
