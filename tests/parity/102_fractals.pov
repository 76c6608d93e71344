// mandel, julia and magnet through function { pattern { } }: every exponent form, every
// exterior and interior type, on a grid of the x-y plane.
#version 3.7;
#macro Show(Name, F)
  #local I = 0;
  #while (I < 9)
    #local J = 0;
    #while (J < 7)
      #local X = -2.1 + I * 0.47;
      #local Y = -1.3 + J * 0.41;
      #debug concat(Name, " ", str(F(X, Y, 0.3), 0, 9), "\n")
      #local J = J + 1;
    #end
    #local I = I + 1;
  #end
#end
Show("mandel", function { pattern { mandel 30 } })
Show("mandel_e3", function { pattern { mandel 30 exponent 3 } })
Show("mandel_e4", function { pattern { mandel 25 exponent 4 } })
Show("mandel_e5", function { pattern { mandel 20 exponent 5 } })
Show("mandel_e8", function { pattern { mandel 20 exponent 8 } })
Show("mandel_ext0", function { pattern { mandel 30 exterior 0, 0.7 } })
Show("mandel_ext2", function { pattern { mandel 30 exterior 2, 0.5 } })
Show("mandel_ext3", function { pattern { mandel 30 exterior 3, 0.5 } })
Show("mandel_ext4", function { pattern { mandel 30 exterior 4, 0.25 } })
Show("mandel_ext5", function { pattern { mandel 30 exterior 5, 0.25 } })
Show("mandel_ext6", function { pattern { mandel 30 exterior 6, 0.2 } })
Show("mandel_int1", function { pattern { mandel 30 interior 1, 2 } })
Show("mandel_int2", function { pattern { mandel 30 interior 2, 0.5 } })
Show("mandel_int3", function { pattern { mandel 30 interior 3, 0.5 } })
Show("mandel_int4", function { pattern { mandel 30 interior 4, 0.5 } })
Show("mandel_int5", function { pattern { mandel 30 interior 5, 0.5 } })
Show("mandel_int6", function { pattern { mandel 30 interior 6, 0.5 } })
Show("mandel_scaled", function { pattern { mandel 50 scale 1.5 translate <-0.5, 0, 0> } })
Show("julia", function { pattern { julia <-0.7, 0.27>, 40 } })
Show("julia_e3", function { pattern { julia <0.4, 0.1>, 30 exponent 3 } })
Show("julia_e4", function { pattern { julia <0.4, 0.1>, 30 exponent 4 } })
Show("julia_e6", function { pattern { julia <0.4, 0.1>, 30 exponent 6 interior 1, 1 } })
Show("julia_int6", function { pattern { julia <-0.2, 0.6>, 40 interior 6, 2 exterior 6, 0.1 } })
Show("magnet1m", function { pattern { magnet 1 mandel 30 } })
Show("magnet2m", function { pattern { magnet 2 mandel 30 } })
Show("magnet1j", function { pattern { magnet 1 julia <0.5, 0.3>, 30 } })
Show("magnet2j", function { pattern { magnet 2 julia <1.2, -0.4>, 30 interior 1, 1 } })
Show("magnet1m_ext", function { pattern { magnet 1 mandel 30 exterior 6, 0.01 interior 2, 1 } })
// The default colour maps: mandel's own (exponent 2 only), the gray ramp for the others.
#macro ShowColour(Name, F)
  #local I = 0;
  #while (I < 9)
    #local J = 0;
    #while (J < 7)
      #local C = F(-2.1 + I * 0.47, -1.3 + J * 0.41, 0);
      #debug concat(Name, " ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 6), "\n")
      #local J = J + 1;
    #end
    #local I = I + 1;
  #end
#end
ShowColour("mandel_pigment", function { pigment { mandel 30 } })
ShowColour("mandel_e3_pigment", function { pigment { mandel 30 exponent 3 } })
ShowColour("julia_pigment", function { pigment { julia <-0.7, 0.27>, 40 } })
