// Shared by the pattern parity scripts 150-185: the 72 points each of them prints its values at
// and the macros that print them. 24 are chosen — the origin, integer lattice points,
// half-integers (the faces of checker's, cells' and brick's cells), a point on the y axis
// (radial's, cylindrical's and the warps' singular line), points a hair off a lattice plane
// (1e-6, 1e-10), negative points, far ones (1.2e4, 1e5, 1.2e5, 2e6, 3e7) and points on hexagon's
// and triangular's edges — and 48 are a seeded spread over [-6, 6]^3 (points 16 to 63).
#include "functions.inc"

#declare PP_Count = 72;
#declare PP = array[PP_Count];
#declare PP[0] = <0, 0, 0>;
#declare PP[1] = <1, 2, 3>;
#declare PP[2] = <-1, -2, -3>;
#declare PP[3] = <0.5, 0.5, 0.5>;
#declare PP[4] = <-0.5, 1.5, -2.5>;
#declare PP[5] = <2, 0, -1>;
#declare PP[6] = <0.25, -0.75, 1.25>;
#declare PP[7] = <100000, 0.3, -0.7>;
#declare PP[8] = <-100000, 100000, 2.5>;
#declare PP[9] = <12345.678, -5432.25, 999.5>;
#declare PP[10] = <0.999999, 1.000001, -0.000001>;
#declare PP[11] = <3, 0.5, -0.5>;
#declare PP[12] = <-0.3, -0.4, -0.5>;
#declare PP[13] = <0.1, 0, 0>;
#declare PP[14] = <0, 0.7, 0>;
#declare PP[15] = <4.75, -3.25, 6.5>;
#declare PP_Seed = seed(1809);
#for (PP_I, 16, 63)
  #declare PP[PP_I] = <rand(PP_Seed) * 12 - 6, rand(PP_Seed) * 12 - 6, rand(PP_Seed) * 12 - 6>;
#end
#declare PP[64] = <1e6 + 0.37, -2e6 - 0.11, 3.3>;
#declare PP[65] = <-1e-10, -1e-10, -1e-10>;
#declare PP[66] = <-2, -0.0000000001, 3.0000000001>;
#declare PP[67] = <0.5, -0.5, -1.5>;
#declare PP[68] = <123456.789, 0.001, -98765.4321>;
#declare PP[69] = <-0.7071067811865476, 0, 0.7071067811865476>;
#declare PP[70] = <1.5, 0.8660254037844386, 0>;
#declare PP[71] = <-3e7, 0.25, 1e7 + 0.5>;

// The value of F (a function of x, y, z) at every point, Digits decimals.
#macro ShowD(Name, F, Digits)
  #for (PP_I, 0, PP_Count - 1)
    #local PP_P = PP[PP_I];
    #debug concat(Name, " ", str(PP_I, 0, 0), " ", str(F(PP_P.x, PP_P.y, PP_P.z), 0, Digits), "\n")
  #end
#end
#macro Show(Name, F) ShowD(Name, F, 12) #end

// The colour of pigment P at every point through functions.inc's eval_pigment, Digits decimals.
#macro ShowPigmentD(Name, P, Digits)
  #for (PP_I, 0, PP_Count - 1)
    #local PP_C = eval_pigment(P, PP[PP_I]);
    #debug concat(Name, " ", str(PP_I, 0, 0), " ", vstr(5, PP_C, ",", 0, Digits), "\n")
  #end
#end
#macro ShowPigment(Name, P) ShowPigmentD(Name, P, 10) #end
