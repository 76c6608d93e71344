// clipped_by and bounded_by through the scene's queries: inside() of clipped objects (the
// point inside the shape and every clip), and of CSG with clipped parts; min_extent() and
// max_extent(), where the clip's or bound's box replaces the object's when it is smaller;
// trace() meeting only the surface the clip keeps, moved with the object's transforms.
#version 3.7;
#declare N = <9,9,9>;
#macro In(O, P) str(inside(O, P), 0, 0) #end
#macro Ext(O) concat(vstr(3, min_extent(O), ",", 0, 4), " ", vstr(3, max_extent(O), ",", 0, 4)) #end
#declare H = sphere { 0, 1 clipped_by { plane { x, 0 } } }
#debug concat(In(H, <-0.5,0,0>), In(H, <0.5,0,0>), In(H, <-2,0,0>), "\n")
#declare HB = sphere { 0, 1 clipped_by { box { <-3,-3,-3>, <0,3,3> } } }
#debug concat(Ext(HB), "\n")
#declare HW = sphere { 0, 1 clipped_by { box { <-30,-30,-30>, <0,30,30> } } }
#debug concat(Ext(HW), "\n")
#declare Two = sphere { 0, 1 clipped_by { box { -2, <0.5, 2, 2> } sphere { <0,0.5,0>, 1 } } }
#debug concat(In(Two, <0.2,0.4,0>), In(Two, <0.2,-0.6,0>), In(Two, <0.7,0.4,0>), "\n")
#declare HT = object { H rotate y * 90 translate <0, 2, 0> }
#debug concat(In(HT, <0,2,0.5>), In(HT, <0,2,-0.5>), "\n")
#declare I = intersection { object { H } box { -0.5, 0.5 } }
#debug concat(In(I, <-0.2,0,0>), In(I, <0.2,0,0>), "\n")
#declare P = trace(H, <5,0,0>, -x, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare HX = object { H scale 2 translate <0, 2, 0> }
#declare P = trace(HX, <5,2,0.5>, -x, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
#declare Q = quartic { < 1, 0, 0, 0, 2, 0, 0, 2, 0, -2.18, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 2, 0, 1.82, 0, 0, 0, 0, 1, 0, -2.18, 0, 0.8281 >
  bounded_by { sphere { 0, 1.5 } } }
#debug concat(Ext(Q), "\n")
#declare U = union { sphere { 0, 1 } sphere { x, 1 } bounded_by { box { -0.5, 0.5 } } }
#debug concat(Ext(U), "\n")
#declare CB = sphere { 0, 1 bounded_by { box { -0.5, 0.5 } } clipped_by { bounded_by } }
#debug concat(Ext(CB), In(CB, <0.4,0,0>), In(CB, <0.6,0,0>), "\n")
#declare NI = sphere { 0, 1 no_image no_reflection }
#declare P = trace(NI, <0,0,-5>, z, N);
#debug concat(vstr(3,P,",",0,4), " ", vstr(3,N,",",0,4), "\n")
