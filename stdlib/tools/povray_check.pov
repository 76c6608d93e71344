// Runs the stdlib NURBS macros under POV-Ray 3.7 (which knows the language but not
// nurbs_patch): NURBS_Patch is replaced by a writer that dumps every patch to a text file,
// which check_nurbs_dump.py then evaluates exactly. Usage: stdlib/tools/check_stdlib.sh
#version 3.7;
global_settings { assumed_gamma 1 }
#include "nurbs_shapes.inc"

#fopen NURBS_Out "nurbs_dump.txt" write

#macro NURBS_Write_Float(F)
  #write(NURBS_Out, str(F, 0, 17), " ")
#end

// The dump format: "patch OU OV NU NV", then the u knots, the v knots, then NU*NV lines
// "x y z w", then "end".
#macro NURBS_Patch(OU, OV, NU, NV, UK, VK, P)
  #write(NURBS_Out, "patch ", str(OU, 0, 0), " ", str(OV, 0, 0), " ", str(NU, 0, 0), " ",
         str(NV, 0, 0), "\n")
  #local K = 0;
  #while (K < NU + OU) NURBS_Write_Float(UK[K]) #local K = K + 1; #end
  #write(NURBS_Out, "\n")
  #local K = 0;
  #while (K < NV + OV) NURBS_Write_Float(VK[K]) #local K = K + 1; #end
  #write(NURBS_Out, "\n")
  #local K = 0;
  #while (K < NU * NV)
    #local Q = P[K];
    NURBS_Write_Float(Q.x) NURBS_Write_Float(Q.y) NURBS_Write_Float(Q.z) NURBS_Write_Float(Q.t)
    #write(NURBS_Out, "\n")
    #local K = K + 1;
  #end
  #write(NURBS_Out, "end\n")
  sphere { 0, 1 }  // stands in for the patch so object contexts stay valid
#end

#macro Case(Name, Params)
  #write(NURBS_Out, "case ", Name, " ")
  #local K = 0;
  #while (K < dimension_size(Params, 1)) NURBS_Write_Float(Params[K]) #local K = K + 1; #end
  #write(NURBS_Out, "\n")
#end

Case("sphere", array[4] {0.5, -2, 3, 1.5})
object { NURBS_Sphere(<0.5, -2, 3>, 1.5) }
Case("sphere", array[4] {0, 0, 0, 1})
object { NURBS_Sphere(<0, 0, 0>, 1) }
Case("torus", array[2] {3, 0.8})
object { NURBS_Torus(3, 0.8) }
Case("cone", array[8] {1, 2, 3, 0.7, -1, 0.5, 4, 0.2})
object { NURBS_Cone(<1, 2, 3>, 0.7, <-1, 0.5, 4>, 0.2) }
Case("cone", array[8] {0, 0, 0, 1, 0, 2, 0, 1})
object { NURBS_Cylinder(<0, 0, 0>, <0, 2, 0>, 1) }
Case("cone", array[8] {0, 0, 0, 0.5, 3, 0, 0, 0.5})
object { NURBS_Cylinder(<0, 0, 0>, <3, 0, 0>, 0.5) }
Case("disk", array[7] {1, 1, 1, 0.3, 1, -2, 2})
object { NURBS_Disk(<1, 1, 1>, <0.3, 1, -2>, 2) }
Case("capped", array[7] {0, 0, 0, 0, 1, 0, 0.5})
object { NURBS_Capped_Cylinder(<0, 0, 0>, <0, 1, 0>, 0.5) }

// A cubic profile revolved: distance from the axis and height follow the profile.
#declare Prof = array[5] {<0.2, 0, 0, 1>, <1, 0.5, 0, 2>, <0.4, 1, 0, 0.5>, <0.9, 1.5, 0, 1>,
                          <0.3, 2, 0, 1>}
#declare ProfK = array[9] {0, 0, 0, 0, 0.4, 1, 1, 1, 1}
Case("revolve", array[1] {0})
object { NURBS_Revolve(4, 5, ProfK, Prof) }

#declare CA = array[4] {<0, 0, 0, 1>, <1, 1, 0, 0.5>, <2, -1, 0.5, 2>, <3, 0, 0, 1>}
#declare CB = array[4] {<0, 0, 2, 1>, <1, 2, 2, 1>, <2, 0, 2.5, 1>, <3, 1, 2, 1>}
#declare CK = array[7] {0, 0, 0, 0.5, 1, 1, 1}
Case("extrude", array[3] {0.5, 1, 2})
object { NURBS_Extrude(3, 4, CK, CA, <0.5, 1, 2>) }
Case("ruled", array[1] {0})
object { NURBS_Ruled(3, 4, CK, CA, CB) }

// Loft through four compatible rational curves (shared weights).
#declare LC = array[4][4];
#declare Kc = 0;
#while (Kc < 4)
  #declare Ic = 0;
  #while (Ic < 4)
    #declare Cp = CA[Ic];
    #declare LC[Kc][Ic] = <Cp.x + 0.3 * Kc * Kc, Cp.y + sin(Kc + Ic), Cp.z + 1.5 * Kc, Cp.t>;
    #declare Ic = Ic + 1;
  #end
  #declare Kc = Kc + 1;
#end
#declare Kc = 0;
#while (Kc < 4)
  Case("loftcurve", array[1] {Kc})
  #declare Row = array[4] {LC[Kc][0], LC[Kc][1], LC[Kc][2], LC[Kc][3]}
  object { NURBS_Ruled(3, 4, CK, Row, Row) }
  #declare Kc = Kc + 1;
#end
Case("loft", array[1] {4})
object { NURBS_Loft(3, 4, CK, 4, LC, 4) }
Case("loft", array[1] {4})
object { NURBS_Loft(3, 4, CK, 4, LC, 3) }

#fclose NURBS_Out
