// POV-Ray's absolute epsilon (1e-10) in =, !=, <=, >= and in truth tests; < and > are exact.
#version 3.7;
#macro S(L, F) #debug concat(L, " ", str(F, 0, 0), "\n") #end
S("1<1+1e-20", (1 < 1 + 1e-20))
S("1>1-1e-11", (1 > 1 - 1e-11))
S("1>=1+1e-11", (1 >= 1 + 1e-11))
S("1>=1+1e-9", (1 >= 1 + 1e-9))
S("1<=1-1e-9", (1 <= 1 - 1e-9))
S("0=1e-9", (0 = 1e-9))
S("0=1e-11", (0 = 1e-11))
S("1e6=1e6+1e-9", (1e6 = 1e6 + 1e-9))
#if (1e-9) S("if 1e-9", 1) #else S("if 1e-9", 0) #end
#if (1e-11) S("if 1e-11", 1) #else S("if 1e-11", 0) #end
#if (-1e-11) S("if -1e-11", 1) #else S("if -1e-11", 0) #end
S("!1e-11", (!1e-11))
S("1e-11&1", (1e-11 & 1))
S("1e-11|0", (1e-11 | 0))
#declare V = (1e-11 ? 5 : 6); S("1e-11?5:6", V)
#while (1e-11) S("while", 1) #break #end
