// What happens after a matched #case without #break, and #switch on expressions.
#version 3.7;
#macro Trace(N)
  #debug concat("N=", str(N, 0, 0), ":")
  #switch (N)
    #case (1)
      #debug " one"
    #case (2)
      #debug " two"
    #break
    #case (3)
      #debug " three"
    #else
      #debug " else"
  #end
  #debug "\n"
#end
Trace(1)
Trace(2)
Trace(3)
Trace(4)
#declare V = 3;
#switch (V * 2 + 1)
  #case (7)
    #debug "seven\n"
  #break
  #case (8)
    #debug "eight\n"
  #break
#end
#switch (0.5)
  #range (0, 1)
    #debug "in unit range\n"
  #break
#end
#switch (42)
  #case (1)
    #debug "not here\n"
  #break
#end
#debug "no match ok\n"
