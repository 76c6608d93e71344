// The function pattern in pigments: an expression of x, y, z, a declared function, internal
// functions and a pattern function inside, with a colour map, transforms, turbulence, warps
// and the wave types; POV-Ray wraps values above 1 and lifts negative ones.
#version 3.7;
#include "functions.inc"
#declare S = seed(3);
#macro ShowColour(Name, F)
  #local I = 0;
  #while (I < 25)
    #local P = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
    #local C = F(P.x, P.y, P.z);
    #debug concat(Name, " ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 6), "\n")
    #local I = I + 1;
  #end
#end
#declare Map = color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] }
#declare G = function (a, b, c) { a * a - b * 0.5 + sin(c) }
#declare H = function { pattern { crackle scale 0.5 } }
ShowColour("xy", function { pigment { function { x * y } color_map { Map } } })
ShowColour("declared", function { pigment { function { G(x, y, z) } color_map { Map } } })
ShowColour("internal", function { pigment { function { f_noise3d(x, y, z) * 1.5 } color_map { Map } } })
ShowColour("pattern_inside", function { pigment { function { H(x, y, z) + 0.3 * y } color_map { Map } } })
ShowColour("negative", function { pigment { function { -abs(x) - 0.2 } color_map { Map } } })
ShowColour("gray", function { pigment { function { (x + y) * 0.3 } } })
ShowColour("modifiers", function { pigment { function { x + z * 0.5 } color_map { Map } scale 0.7 rotate 30 * y turbulence 0.3 sine_wave frequency 2 } })
ShowColour("warped", function { pigment { function { sqrt(x * x + z * z) } color_map { Map } warp { repeat x * 1.5 } } })
