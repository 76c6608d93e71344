// vlength vnormalize vdot vcross vrotate vaxis_rotate.
#version 3.7;
#macro V3(L, A) #debug concat(L, " <", vstr(3, A, ", ", 0, 6), ">\n") #end
#macro F(L, A) #debug concat(L, " ", str(A, 0, 6), "\n") #end
F("vlength(<3,4,0>)", vlength(<3, 4, 0>))
F("vlength(<1,1,1>)", vlength(<1, 1, 1>))
V3("vnormalize(<3,0,4>)", vnormalize(<3, 0, 4>))
V3("vnormalize(<1,1,1>)", vnormalize(<1, 1, 1>))
F("vdot(x,y)", vdot(x, y))
F("vdot(<1,2,3>,<4,5,6>)", vdot(<1, 2, 3>, <4, 5, 6>))
V3("vcross(x,y)", vcross(x, y))
V3("vcross(y,x)", vcross(y, x))
V3("vcross(<1,2,3>,<4,5,6>)", vcross(<1, 2, 3>, <4, 5, 6>))
V3("vrotate(x,<0,0,90>)", vrotate(x, <0, 0, 90>))
V3("vrotate(x,<0,90,0>)", vrotate(x, <0, 90, 0>))
V3("vrotate(y,<90,0,0>)", vrotate(y, <90, 0, 0>))
V3("vrotate(<1,2,3>,<30,45,60>)", vrotate(<1, 2, 3>, <30, 45, 60>))
V3("vaxis_rotate(x,y,90)", vaxis_rotate(x, y, 90))
V3("vaxis_rotate(<1,2,3>,<1,1,0>,30)", vaxis_rotate(<1, 2, 3>, <1, 1, 0>, 30))
F("vlength(vcross(x,z))", vlength(vcross(x, z)))
