// #undef of globals and locals, from inside macros.
#version 3.7;
#declare G = 1;
#macro Kill() #undef G #end
Kill()
#ifdef (G) #debug "G alive\n" #else #debug "G undefined\n" #end
#declare G = 2;
#debug concat("G back ", str(G, 0, 0), "\n")
#macro LocalKill()
  #local L = 5;
  #undef L
  #ifdef (L) #debug "L alive\n" #else #debug "L undefined\n" #end
#end
LocalKill()
#declare H = 3;
#macro ShadowKill()
  #local H = 4;
  #undef H
  #ifdef (H) #debug concat("H is ", str(H, 0, 0), "\n") #else #debug "no H\n" #end
#end
ShadowKill()
#debug concat("global H ", str(H, 0, 0), "\n")
