// #if / #elseif / #else chains and nesting.
#version 3.7;
#macro Grade(S)
  #if (S >= 90)
    #debug "A"
  #elseif (S >= 80)
    #debug "B"
  #elseif (S >= 70)
    #debug "C"
  #else
    #debug "F"
  #end
#end
#for (S, 65, 100, 5)
  Grade(S)
#end
#debug "\n"
#if (1)
  #if (0)
    #debug "wrong\n"
  #else
    #if (2 > 1)
      #debug "nested ok\n"
    #end
  #end
#end
#if (0)
  #debug "wrong\n"
#elseif (0)
  #debug "wrong\n"
#end
#debug "no branch taken ok\n"
#if (0.0001)
  #debug "small nonzero is true\n"
#end
#if (-1)
  #debug "negative is true\n"
#end
#if (1e-20)
  #debug "tiny true\n"
#else
  #debug "tiny false\n"
#end
#debug "done\n"
