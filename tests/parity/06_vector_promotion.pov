// Vector arithmetic, promotion of floats and of shorter vectors.
#version 3.7;
#macro V3(L, A) #debug concat(L, " <", vstr(3, A, ", ", 0, 3), ">\n") #end
#macro V5(L, A) #debug concat(L, " <", vstr(5, A, ", ", 0, 3), ">\n") #end
V3("v+1", <1,2,3> + 1)
V3("1+v", 1 + <1,2,3>)
V3("v*v", <1,2,3> * <2,3,4>)
V3("v/v", <1,2,3> / <2,4,8>)
V3("v-v", <1,2,3> - <3,2,1>)
V3("2*x", 2*x)
V3("x+y+z", x+y+z)
V3("-v", -<1,-2,3>)
V3("v/2", <1,2,3>/2)
V5("2d+3d", <1,2> + <1,2,3>)
V5("2d", <1,2>)
V5("5d", <1,2,3,4,5>)
V5("u", u)
V5("v", v)
V5("3d", <1,2,3>)
V5("4d+1", <1,2,3,4> + 1)
V3("(1+2)*v", (1+2)*<1,1,1>)
V3("nested", <1+1, 2*3, -(4)>)
V3("vec of exprs", <pi, 1/4, 2-5>)
