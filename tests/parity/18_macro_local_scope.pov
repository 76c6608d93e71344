// #local inside macros shadows globals and vanishes after the call.
#version 3.7;
#declare X = 1;
#macro M()
  #local X = 100;
  #debug concat("inside ", str(X, 0, 0), "\n")
#end
M()
#debug concat("outside ", str(X, 0, 0), "\n")
#macro N()
  #local Tmp = 5;
  #declare Global = Tmp * 2;
#end
N()
#debug concat("Global ", str(Global, 0, 0), "\n")
#ifdef (Tmp)
  #debug "Tmp leaked\n"
#else
  #debug "Tmp gone\n"
#end
#macro Outer()
  #local V = 1;
  Inner()
  #debug concat("outer sees ", str(V, 0, 0), "\n")
#end
#macro Inner()
  #local V = 2;
  #debug concat("inner sees ", str(V, 0, 0), "\n")
#end
Outer()
#macro UsesGlobal() #debug concat("global X ", str(X, 0, 0), "\n") #end
UsesGlobal()
#macro Shadow(X) #debug concat("param X ", str(X, 0, 0), "\n") #end
Shadow(9)
#debug concat("X still ", str(X, 0, 0), "\n")
