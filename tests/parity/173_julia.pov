// julia per constant, exponent and exterior/interior type, on a grid of the plane and at the
// shared points.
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
Show("julia", function { pattern { julia <-0.75, 0.12>, 30  } })
ShowGrid("julia", function { pattern { julia <-0.75, 0.12>, 30  } })
Show("julia_e3", function { pattern { julia <-0.75, 0.12>, 30 exponent 3 } })
ShowGrid("julia_e3", function { pattern { julia <-0.75, 0.12>, 30 exponent 3 } })
Show("julia_e4", function { pattern { julia <-0.75, 0.12>, 30 exponent 4 } })
ShowGrid("julia_e4", function { pattern { julia <-0.75, 0.12>, 30 exponent 4 } })
Show("julia_e5", function { pattern { julia <-0.75, 0.12>, 30 exponent 5 } })
ShowGrid("julia_e5", function { pattern { julia <-0.75, 0.12>, 30 exponent 5 } })
Show("julia_e7", function { pattern { julia <-0.75, 0.12>, 30 exponent 7 } })
ShowGrid("julia_e7", function { pattern { julia <-0.75, 0.12>, 30 exponent 7 } })
Show("julia_ext0", function { pattern { julia <-0.75, 0.12>, 30 exterior 0, 0.7 } })
ShowGrid("julia_ext0", function { pattern { julia <-0.75, 0.12>, 30 exterior 0, 0.7 } })
Show("julia_ext2", function { pattern { julia <-0.75, 0.12>, 30 exterior 2, 0.5 } })
ShowGrid("julia_ext2", function { pattern { julia <-0.75, 0.12>, 30 exterior 2, 0.5 } })
Show("julia_ext3", function { pattern { julia <-0.75, 0.12>, 30 exterior 3, 0.5 } })
ShowGrid("julia_ext3", function { pattern { julia <-0.75, 0.12>, 30 exterior 3, 0.5 } })
Show("julia_ext4", function { pattern { julia <-0.75, 0.12>, 30 exterior 4, 0.25 } })
ShowGrid("julia_ext4", function { pattern { julia <-0.75, 0.12>, 30 exterior 4, 0.25 } })
Show("julia_ext5", function { pattern { julia <-0.75, 0.12>, 30 exterior 5, 0.25 } })
ShowGrid("julia_ext5", function { pattern { julia <-0.75, 0.12>, 30 exterior 5, 0.25 } })
Show("julia_ext6", function { pattern { julia <-0.75, 0.12>, 30 exterior 6, 0.2 } })
ShowGrid("julia_ext6", function { pattern { julia <-0.75, 0.12>, 30 exterior 6, 0.2 } })
Show("julia_int0", function { pattern { julia <-0.75, 0.12>, 30 interior 0, 0.4 } })
ShowGrid("julia_int0", function { pattern { julia <-0.75, 0.12>, 30 interior 0, 0.4 } })
Show("julia_int1", function { pattern { julia <-0.75, 0.12>, 30 interior 1, 2 } })
ShowGrid("julia_int1", function { pattern { julia <-0.75, 0.12>, 30 interior 1, 2 } })
Show("julia_int2", function { pattern { julia <-0.75, 0.12>, 30 interior 2, 0.5 } })
ShowGrid("julia_int2", function { pattern { julia <-0.75, 0.12>, 30 interior 2, 0.5 } })
Show("julia_int3", function { pattern { julia <-0.75, 0.12>, 30 interior 3, 0.5 } })
ShowGrid("julia_int3", function { pattern { julia <-0.75, 0.12>, 30 interior 3, 0.5 } })
Show("julia_int4", function { pattern { julia <-0.75, 0.12>, 30 interior 4, 0.5 } })
ShowGrid("julia_int4", function { pattern { julia <-0.75, 0.12>, 30 interior 4, 0.5 } })
Show("julia_int5", function { pattern { julia <-0.75, 0.12>, 30 interior 5, 0.5 } })
ShowGrid("julia_int5", function { pattern { julia <-0.75, 0.12>, 30 interior 5, 0.5 } })
Show("julia_int6", function { pattern { julia <-0.75, 0.12>, 30 interior 6, 0.5 } })
ShowGrid("julia_int6", function { pattern { julia <-0.75, 0.12>, 30 interior 6, 0.5 } })
Show("julia_e3_ext3_int4", function { pattern { julia <-0.75, 0.12>, 30 exponent 3 exterior 3, 1 interior 4, 1 } })
ShowGrid("julia_e3_ext3_int4", function { pattern { julia <-0.75, 0.12>, 30 exponent 3 exterior 3, 1 interior 4, 1 } })
Show("julia_c2", function { pattern { julia <0.285, 0.01>, 40  } })
ShowGrid("julia_c2", function { pattern { julia <0.285, 0.01>, 40  } })
Show("julia_c2_e4", function { pattern { julia <0.285, 0.01>, 40 exponent 4 interior 1, 1 } })
ShowGrid("julia_c2_e4", function { pattern { julia <0.285, 0.01>, 40 exponent 4 interior 1, 1 } })
ShowPigment("julia_pigment", pigment { julia <0.3, 0.5>, 20 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
