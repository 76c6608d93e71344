// mandel per exponent and exterior/interior type, on a grid of the plane and at the shared
// points (most of which escape at once).
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
// A 9 x 8 grid of the x-y plane over the sets, at z = 0.3, besides the shared points.
#macro ShowGrid(Name, F)
  #for (I, 0, 8)
    #for (J, 0, 7)
      #local X = -2.05 + I * 0.41;
      #local Y = -1.37 + J * 0.39;
      #debug concat(Name, " grid ", str(I, 0, 0), ",", str(J, 0, 0), " ", str(F(X, Y, 0.3), 0, 12), "\n")
    #end
  #end
#end
Show("mandel", function { pattern { mandel 30  } })
ShowGrid("mandel", function { pattern { mandel 30  } })
Show("mandel_e3", function { pattern { mandel 30 exponent 3 } })
ShowGrid("mandel_e3", function { pattern { mandel 30 exponent 3 } })
Show("mandel_e4", function { pattern { mandel 30 exponent 4 } })
ShowGrid("mandel_e4", function { pattern { mandel 30 exponent 4 } })
Show("mandel_e5", function { pattern { mandel 30 exponent 5 } })
ShowGrid("mandel_e5", function { pattern { mandel 30 exponent 5 } })
Show("mandel_e7", function { pattern { mandel 30 exponent 7 } })
ShowGrid("mandel_e7", function { pattern { mandel 30 exponent 7 } })
Show("mandel_ext0", function { pattern { mandel 30 exterior 0, 0.7 } })
ShowGrid("mandel_ext0", function { pattern { mandel 30 exterior 0, 0.7 } })
Show("mandel_ext2", function { pattern { mandel 30 exterior 2, 0.5 } })
ShowGrid("mandel_ext2", function { pattern { mandel 30 exterior 2, 0.5 } })
Show("mandel_ext3", function { pattern { mandel 30 exterior 3, 0.5 } })
ShowGrid("mandel_ext3", function { pattern { mandel 30 exterior 3, 0.5 } })
Show("mandel_ext4", function { pattern { mandel 30 exterior 4, 0.25 } })
ShowGrid("mandel_ext4", function { pattern { mandel 30 exterior 4, 0.25 } })
Show("mandel_ext5", function { pattern { mandel 30 exterior 5, 0.25 } })
ShowGrid("mandel_ext5", function { pattern { mandel 30 exterior 5, 0.25 } })
Show("mandel_ext6", function { pattern { mandel 30 exterior 6, 0.2 } })
ShowGrid("mandel_ext6", function { pattern { mandel 30 exterior 6, 0.2 } })
Show("mandel_int0", function { pattern { mandel 30 interior 0, 0.4 } })
ShowGrid("mandel_int0", function { pattern { mandel 30 interior 0, 0.4 } })
Show("mandel_int1", function { pattern { mandel 30 interior 1, 2 } })
ShowGrid("mandel_int1", function { pattern { mandel 30 interior 1, 2 } })
Show("mandel_int2", function { pattern { mandel 30 interior 2, 0.5 } })
ShowGrid("mandel_int2", function { pattern { mandel 30 interior 2, 0.5 } })
Show("mandel_int3", function { pattern { mandel 30 interior 3, 0.5 } })
ShowGrid("mandel_int3", function { pattern { mandel 30 interior 3, 0.5 } })
Show("mandel_int4", function { pattern { mandel 30 interior 4, 0.5 } })
ShowGrid("mandel_int4", function { pattern { mandel 30 interior 4, 0.5 } })
Show("mandel_int5", function { pattern { mandel 30 interior 5, 0.5 } })
ShowGrid("mandel_int5", function { pattern { mandel 30 interior 5, 0.5 } })
Show("mandel_int6", function { pattern { mandel 30 interior 6, 0.5 } })
ShowGrid("mandel_int6", function { pattern { mandel 30 interior 6, 0.5 } })
Show("mandel_e3_ext3_int4", function { pattern { mandel 30 exponent 3 exterior 3, 1 interior 4, 1 } })
ShowGrid("mandel_e3_ext3_int4", function { pattern { mandel 30 exponent 3 exterior 3, 1 interior 4, 1 } })
ShowPigment("mandel_pigment", pigment { mandel 25 })
ShowPigment("mandel_e3_pigment", pigment { mandel 25 exponent 3 })
