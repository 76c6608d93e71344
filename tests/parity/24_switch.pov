// #switch with #case, #range, #break, #else and fall-through.
#version 3.7;
#macro Classify(N)
  #switch (N)
    #case (0)
      #debug "zero"
    #break
    #case (1)
    #case (2)
      #debug "one-or-two"
    #break
    #range (3, 5)
      #debug "three-to-five"
    #break
    #range (5, 10)
      #debug "five-to-ten"
    #break
    #else
      #debug "other"
  #end
  #debug "\n"
#end
#for (I, -1, 11)
  #debug concat(str(I, 0, 0), ": ")
  Classify(I)
#end
Classify(2.5)
Classify(4.5)
