// The POV-Ray 3.7 values renderer/texture/noise_test.cpp expects, measured with
//   povray +Irenderer/texture/noise_test_values.pov -D -F +W8 +H8
// which prints them as #debug text on stderr (one value a line, to stay clear of POV-Ray's
// wrapping of long lines).
#version 3.7;
#include "functions.inc"
#declare Points = array[7] {<0.5, 0.25, 0.125>, <-1.3, 2.7, -0.4>, <3, 4, 5>, <-7, 0, 12>,
  <100000.5, -99999.25, 12345.75>, <-0.00000000001, 0.5, 0.5>, <-2.00000000005, 1.5, -3.75>}
#macro Show(Label, A) #debug concat(Label, " ", vstr(3, A, " ", 0, 15), "\n") #end
#macro ShowFloat(Label, F) #debug concat(Label, " ", str(F, 0, 15), "\n") #end

// Noise(P, generator): f_noise_generator(x, y, z, G) is POV-Ray's Noise with generator G.
#for (I, 0, 6)
  #declare P = Points[I];
  Show("point", P)
  #for (G, 1, 3)
    ShowFloat(concat("noise", str(G, 0, 0)), f_noise_generator(P.x, P.y, P.z, G))
  #end
#end

// VectorNoise (one octave) and VectorTurbulence.
#for (I, 0, 6)
  #declare P = Points[I];
  Show("point", P)
  Show("vnoise", vturbulence(2, 0.5, 1, P))
  Show("vturb_2_0.5_6", vturbulence(2, 0.5, 6, P))
  Show("vturb_2.1_0.45_6", vturbulence(2.1, 0.45, 6, P))
  Show("vturb_3_0.7_3", vturbulence(3, 0.7, 3, P))
#end

// Turbulence, through marble: with turbulence <0.1, 0, 0> and ramp_wave its value at P is
// fmod(P.x + 0.1 * Turbulence(P), 1.00001) (POV-Ray wraps pattern values at 1.00001).
#declare MarblePoints = array[3] {<10.3, 0.7, -1.2>, <4.25, -3.5, 8.125>,
  <12345.5, -678.25, 0.75>}
#for (G, 1, 3)
  #declare F = function { pattern { marble ramp_wave noise_generator G
                                    turbulence <0.1, 0, 0> octaves 6 lambda 2.1 omega 0.45 } }
  #for (I, 0, 2)
    #declare P = MarblePoints[I];
    Show("point", P)
    ShowFloat(concat("marble", str(G, 0, 0)), F(P.x, P.y, P.z))
  #end
  #undef F
#end
