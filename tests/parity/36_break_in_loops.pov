// #break leaves the innermost #while or #for loop (POV-Ray 3.7).
#version 3.7;
#declare I = 0;
#while (1)
  #declare I = I + 1;
  #if (I >= 4) #break #end
#end
#debug concat("while stopped at ", str(I, 0, 0), "\n")
#for (J, 1, 100)
  #if (J * J > 50) #break #end
  #debug concat(str(J, 0, 0), " ")
#end
#debug "\n"
#for (A, 1, 3)
  #for (B, 1, 3)
    #if (B > A) #break #end
    #debug concat(str(A, 0, 0), str(B, 0, 0), " ")
  #end
#end
#debug "\n"
