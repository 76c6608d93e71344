// tiling 1 to 9 at 40 points each (seeded, x and z in [-7, 7]), through the red of a
// pigment whose colour map is the gray ramp: POV-Ray 3.7.0 takes tiling in pigments but not
// in pattern { } ("No matching } in 'pattern'"). The points include ones near the origin for
// the Penrose tilings.
#version 3.7;
#declare S = seed(130);
#macro Show(N)
  #local F = function { pigment { tiling N color_map { [0 rgb 0] [1 rgb 1] } } }
  #local I = 0;
  #while (I < 40)
    #local R = (I < 8 ? 0.6 : 7);
    #local P = <(rand(S) * 2 - 1) * R, rand(S) * 4 - 2, (rand(S) * 2 - 1) * R>;
    #debug concat("tiling ", str(N, 0, 0), " ", str(F(P.x, P.y, P.z).red, 0, 9), "\n")
    #local I = I + 1;
  #end
#end
#for (N, 1, 9)
  Show(N)
#end
// The pattern modifiers act on tiling and pavement as on any continuous pattern (frequency,
// phase, the waves, turbulence, transforms, warps), and their default map is the gray ramp.
#macro ShowPigment(Name, F)
  #local I = 0;
  #while (I < 12)
    #local P = <rand(S) * 10 - 5, rand(S) * 2 - 1, rand(S) * 10 - 5>;
    #local C = F(P.x, P.y, P.z);
    #debug concat(Name, " ", str(C.red, 0, 9), " ", str(C.green, 0, 9), "\n")
    #local I = I + 1;
  #end
#end
#declare Map = color_map { [0 rgb <0, 1, 0>] [1 rgb <1, 0, 0>] }
ShowPigment("default_map", function { pigment { tiling 9 } })
ShowPigment("pavement_default_map", function { pigment { pavement } })
ShowPigment("freq_phase", function { pigment { tiling 4 color_map { Map } frequency 2.5 phase 0.3 } })
ShowPigment("sine", function { pigment { tiling 8 color_map { Map } sine_wave } })
ShowPigment("turbulence", function { pigment { tiling 6 color_map { Map } turbulence 0.4 octaves 3 } })
ShowPigment("transformed", function { pigment { tiling 7 color_map { Map } rotate <20, 35, 0> scale 0.6 translate 0.3 } })
ShowPigment("warped", function { pigment { pavement number_of_sides 4 number_of_tiles 4 pattern 3 color_map { Map } warp { repeat x * 1.7 flip z } } })
ShowPigment("pavement_freq", function { pigment { pavement number_of_sides 6 number_of_tiles 4 pattern 6 interior 1 color_map { Map } frequency -1.5 triangle_wave } })
