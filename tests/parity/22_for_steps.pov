// #for with default, fractional and negative steps, and empty ranges.
#version 3.7;
#for (I, 1, 5)
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#for (I, 0, 10, 3)
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#for (I, 0, 1, 0.25)
  #debug concat(str(I, 0, 2), " ")
#end
#debug "\n"
#for (I, 5, 1, -1)
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#for (I, 10, 0, -2.5)
  #debug concat(str(I, 0, 1), " ")
#end
#debug "\n"
#for (I, 5, 1)
  #debug "never\n"
#end
#for (I, 1, 5, -1)
  #debug "never\n"
#end
#debug "empty ranges done\n"
#for (I, 3, 3)
  #debug concat("single ", str(I, 0, 0), "\n")
#end
#for (I, 0, 0.9, 0.3)
  #debug concat(str(I, 0, 1), " ")
#end
#debug "\n"
#for (I, -2, 2)
  #debug concat(str(I, 0, 0), " ")
#end
#debug "\n"
#for (I, 1, 3)
  #debug concat("after loop var ", str(I, 0, 0), "\n")
#end
#debug concat("I after ", str(I, 0, 0), "\n")
