// density_file df3: POV-Ray's spiral.df3 (50 x 50 x 5 voxels of 8 bits, beside its include
// files) read through function { pattern { } } at random points of the unit cube and a little
// beyond it, with no interpolation, trilinear and tricubic (whose neighbours wrap round the
// grid's edges as POV-Ray's unsigned arithmetic makes them), transformed, and as a pigment.
#version 3.7;
#declare S = seed(140);
#declare D0 = function { pattern { density_file df3 "spiral.df3" } }
#declare D1 = function { pattern { density_file df3 "spiral.df3" interpolate 1 } }
#declare D2 = function { pattern { density_file df3 "spiral.df3" interpolate 2 } }
#declare D3 = function { pattern { density_file df3 "spiral.df3" interpolate 1
                                   translate -0.5 scale <2, 2, 0.2> } }
#declare P = function { pigment { density_file df3 "spiral.df3" interpolate 2
                                  color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] } } }
#macro Show(Name, F, Lo, Hi)
  #local I = 0;
  #while (I < 30)
    #local Q = <Lo + rand(S) * (Hi - Lo), Lo + rand(S) * (Hi - Lo), Lo + rand(S) * (Hi - Lo)>;
    #debug concat(Name, " ", vstr(3, Q, " ", 0, 4), " ", str(F(Q.x, Q.y, Q.z), 0, 9), "\n")
    #local I = I + 1;
  #end
#end
Show("none", D0, -0.1, 1.1)
Show("trilinear", D1, 0, 1)
Show("tricubic", D2, 0, 1)
Show("moved", D3, -1, 1)
// Across the file: along x and y, and along z, whose 5 voxels make the tricubic neighbours
// wrap (one "before" voxel 0 is (2^64 - 1) mod 5 = 0, as POV-Ray's unsigned arithmetic has it).
#for (X, 0, 1, 0.0625)
  #debug concat("across ", str(X, 0, 4), " ", str(D0(X, 0.5, 0.5), 0, 9), " ",
                str(D1(X, 0.5, 0.5), 0, 9), " ", str(D2(X, 0.5, 0.5), 0, 9), " ",
                str(D2(0.47, X * 0.999, 0.5), 0, 9), " ", str(D1(0.47, 0.52, X * 0.999), 0, 9),
                " ", str(D2(0.47, 0.52, X * 0.999), 0, 9), "\n")
#end
#local I = 0;
#while (I < 10)
  #local Q = <rand(S), rand(S), rand(S)>;
  #local C = P(Q.x, Q.y, Q.z);
  #debug concat("pigment ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 6), "\n")
  #local I = I + 1;
#end
