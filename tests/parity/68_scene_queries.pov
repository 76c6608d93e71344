// trace(), inside(), min_extent(), max_extent(): the scene's questions to its geometry.
#declare N = <9,9,9>;
#declare S = sphere { <0,0,0>, 1 translate x }
#declare P = trace(S, <1,0,-5>, z, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare P = trace(S, <5,5,-5>, z, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare P = trace(S, <1,0,0>, <0,0,2>);
#debug concat(vstr(3,P,",",0,4), "\n")
#declare B = box { -1, 1 rotate 45*y }
#debug concat(vstr(3,min_extent(B),",",0,4), " ", vstr(3,max_extent(B),",",0,4), "\n")
#declare U = union { sphere {0,1} box {<2,2,2>,<3,4,5>} }
#debug concat(vstr(3,min_extent(U),",",0,4), " ", vstr(3,max_extent(U),",",0,4), "\n")
#declare I = intersection { sphere {0,1} box {<0.5,0,0>,<3,4,5>} }
#debug concat(vstr(3,min_extent(I),",",0,4), " ", vstr(3,max_extent(I),",",0,4), "\n")
#declare D = difference { box {-1,1} sphere {0,1.2} }
#debug concat(vstr(3,min_extent(D),",",0,4), " ", vstr(3,max_extent(D),",",0,4), "\n")
#debug concat(str(inside(S, <1,0,0>),0,0), str(inside(S, <3,0,0>),0,0), str(inside(D, <0.99,0.99,0.99>),0,0), "\n")
#declare Pl = plane { y, 0 }
#debug concat(vstr(3,min_extent(Pl),",",0,4), " ", vstr(3,max_extent(Pl),",",0,4), "\n")
#declare T = torus { 2, 0.5 scale <1,2,1> }
#debug concat(vstr(3,min_extent(T),",",0,4), " ", vstr(3,max_extent(T),",",0,4), "\n")
#declare P = trace(S, <1,0,0>, z, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare P = trace(S, <1,0,0>, <0,0,-3>, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare Pl = plane { y, 0 }
#declare P = trace(Pl, <0,-1,0>, y, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare P = trace(S, <1,0,-1>, z, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
// A NURBS-free mesh and a transformed CSG, traced in a loop as scenes place things on terrain.
#declare Ground = union {
  triangle { <-5, 0, -5>, <5, 0, -5>, <5, 1, 5> }
  triangle { <-5, 0, -5>, <5, 1, 5>, <-5, 1, 5> }
  rotate 10*x translate y
}
#for (I, -2, 2)
  #declare H = trace(Ground, <I, 10, I>, -y, N);
  #debug concat(vstr(3, H, ",", 0, 4), " ", vstr(3, N, ",", 0, 4), "\n")
#end
#debug concat(vstr(3, min_extent(Ground), ",", 0, 4), " ", vstr(3, max_extent(Ground), ",", 0, 4), "\n")
#declare Cyl = cylinder { <0,0,0>, <0,2,0>, 0.5 scale <2,1,1> rotate 30*z }
#debug concat(vstr(3, min_extent(Cyl), ",", 0, 4), " ", vstr(3, max_extent(Cyl), ",", 0, 4), "\n")
#debug concat(str(inside(Cyl, <0,0.5,0>), 0, 0), str(inside(Cyl, <3,3,3>), 0, 0), "\n")
