// tiling 19 to 27 at 40 points each (seeded, x and z in [-7, 7]), through the red of a
// pigment whose colour map is the gray ramp: POV-Ray 3.7.0 takes tiling in pigments but not
// in pattern { } ("No matching } in 'pattern'"). The points include ones near the origin for
// the Penrose tilings.
#version 3.7;
#declare S = seed(132);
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
#for (N, 19, 27)
  Show(N)
#end
