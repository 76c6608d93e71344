// Assigning the #for variable inside the loop body.
#version 3.7;
#for (I, 1, 10)
  #debug concat(str(I, 0, 0), " ")
  #declare I = I + 2;
#end
#debug "\n"
#for (I, 0, 3)
  #local I = I * 2;
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
