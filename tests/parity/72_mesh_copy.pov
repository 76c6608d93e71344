// mesh { M ... }: a copy of a declared mesh, moved by its modifiers (the mesh_camera demos).
#declare M = mesh { triangle { 0, x, y } triangle { 0, y, z } }
#declare N = mesh { M translate x }
#debug concat(vstr(3,max_extent(N),",",0,2), " ", vstr(3,min_extent(N),",",0,2),"\n")
#declare T = trace(N, <1.2,0.2,-5>, z);
#debug concat(vstr(3,T,",",0,2),"\n")
