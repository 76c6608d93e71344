// #debug text pieces join on one line; the console breaks lines longer than 80 columns.
#version 3.7;
#debug "part one, "
#debug "part two, "
#debug "part three\n"
#declare Long = "";
#for (I, 1, 30)
  #declare Long = concat(Long, "abcde");
#end
#debug concat(Long, "\n")
#for (I, 0, 99)
  #debug str(mod(I, 10), 0, 0)
#end
#debug "\n"
#debug "carriage\rreturn\n"
#debug "two\n\nblank lines\n"
#debug concat(str(1e100, 0, 0), "\n")
#for (I, 1, 9)
  #debug "1234567890"
#end
#debug "\n"
#for (I, 1, 8)
  #debug "abcdefghij"
#end
#debug "\nexactly 80 above\n"
#for (I, 1, 16)
  #debug "abcdefghij"
#end
#debug "\nexactly 160 above\n"
