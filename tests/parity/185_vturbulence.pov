// vturbulence(lambda, omega, octaves, P) per noise_generator (default 2, then 1 and 3),
// with octaves 1 to 10, varied omega and lambda.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
#macro ShowV(Name, T, O, L, Ng)
  #for (PP_I, 0, PP_Count - 1)
    #local PP_V = vturbulence(L, O, T, PP[PP_I]);
    #debug concat(Name, " ", str(PP_I, 0, 0), " ", vstr(3, PP_V, ",", 0, 12), "\n")
  #end
#end
global_settings { noise_generator 2 }
ShowV("vturb_ng2_6_0.5_2", 6, 0.5, 2, 2)
ShowV("vturb_ng2_1_0.5_2", 1, 0.5, 2, 2)
ShowV("vturb_ng2_3_0.7_2.5", 3, 0.7, 2.5, 2)
ShowV("vturb_ng2_10_0.3_1.5", 10, 0.3, 1.5, 2)
ShowV("vturb_ng2_4_1_3", 4, 1, 3, 2)
global_settings { noise_generator 1 }
ShowV("vturb_ng1_6_0.5_2", 6, 0.5, 2, 1)
ShowV("vturb_ng1_1_0.5_2", 1, 0.5, 2, 1)
ShowV("vturb_ng1_3_0.7_2.5", 3, 0.7, 2.5, 1)
ShowV("vturb_ng1_10_0.3_1.5", 10, 0.3, 1.5, 1)
ShowV("vturb_ng1_4_1_3", 4, 1, 3, 1)
global_settings { noise_generator 3 }
ShowV("vturb_ng3_6_0.5_2", 6, 0.5, 2, 3)
ShowV("vturb_ng3_1_0.5_2", 1, 0.5, 2, 3)
ShowV("vturb_ng3_3_0.7_2.5", 3, 0.7, 2.5, 3)
ShowV("vturb_ng3_10_0.3_1.5", 10, 0.3, 1.5, 3)
ShowV("vturb_ng3_4_1_3", 4, 1, 3, 3)
