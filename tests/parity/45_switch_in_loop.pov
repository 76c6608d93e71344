// #switch inside loops: #break ends the #switch only.
#version 3.7;
#for (I, 0, 5)
  #switch (mod(I, 3))
    #case (0)
      #debug "fizz "
    #break
    #case (1)
      #debug "one "
    #break
    #else
      #debug "two "
  #end
#end
#debug "\n"
#declare I = 0;
#while (I < 4)
  #switch (I)
    #range (0, 1)
      #debug concat("low", str(I, 0, 0), " ")
    #break
    #range (2, 3)
      #debug concat("high", str(I, 0, 0), " ")
    #break
  #end
  #declare I = I + 1;
#end
#debug "\n"
#switch (2)
  #case (2)
    #switch (5)
      #case (5) #debug "inner " #break
    #end
    #debug "outer\n"
  #break
#end
