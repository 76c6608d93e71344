// Nested #for loops building a multiplication table and a triangle.
#version 3.7;
#for (R, 1, 5)
  #for (C, 1, 5)
    #debug str(R * C, 4, 0)
  #end
  #debug "\n"
#end
#for (R, 1, 4)
  #for (C, 1, R)
    #debug "*"
  #end
  #debug "\n"
#end
#declare Count = 0;
#for (A, 0, 9) #for (B, A, 9) #declare Count = Count + 1; #end #end
#debug concat("pairs ", str(Count, 0, 0), "\n")
