// The components of a pigment function's colour read in a function body (`F(x, y, z).red`),
// as functions.inc's f_hexagon and the woods' gamma macros use them: every member
// name POV-Ray's function compiler takes, pigments with filter and transmit, patterns with
// noise, nested calls, and a function pattern built on them.
#version 3.7;
#include "functions.inc"

#declare Points = array[6] {<0.3, -1.2, 2.5>, <-2.7, 0.45, 1.3>, <5.1, 3.3, -0.8>,
                            <0.9, 0.2, -1.7>, <0.25, 0.5, 0.75>, <-0.61, -0.37, 0.07>}
#macro Show(Name, F)
    #for (I, 0, 5)
        #debug concat(Name, " ", str(I, 0, 0), " ",
                      str(F(Points[I].x, Points[I].y, Points[I].z), 0, 9), "\n")
    #end
#end

#declare Grad = function { pigment { gradient x color_map {
    [0 rgbft <0.1, 0.5, 0.9, 0.2, 0.3>] [1 rgbft <0.9, 0.25, 0.75, 0.4, 0.1>] } scale 3 } }
#declare Noisy = function { pigment { bozo color_map {
    [0 rgb <1, 0.2, 0>] [0.5 rgbf <0, 0.8, 0.4, 0.5>] [1 rgbt <0.2, 0, 1, 0.6>] }
    turbulence 0.4 scale 0.7 } }

#declare Fx = function { Grad(x, y, z).x }
Show("x", Fx)
#declare Fu = function { Grad(x, y, z).u }
Show("u", Fu)
#declare Fv = function { Grad(x, y, z).v }
Show("v", Fv)
#declare Fz = function { Grad(x, y, z).z }
Show("z", Fz)
#declare Ft = function { Grad(x, y, z).t }
Show("t", Ft)
#declare Fred = function { Noisy(x, y, z).red }
Show("red", Fred)
#declare Fgreen = function { Noisy(x, y, z).green }
Show("green", Fgreen)
#declare Fblue = function { Noisy(x, y, z).blue }
Show("blue", Fblue)
#declare Ffilter = function { Noisy(x, y, z).filter }
Show("filter", Ffilter)
#declare Ftransmit = function { Noisy(x, y, z).transmit }
Show("transmit", Ftransmit)
#declare Fgray = function { Noisy(x, y, z).gray }
Show("gray", Fgray)
#declare Fgrey = function { Grad(x, y, z).grey }
Show("grey", Fgrey)
#declare Fhf = function { Noisy(x, y, z).hf }
Show("hf", Fhf)
// Arguments that are expressions, members in arithmetic, a call inside a call.
#declare Mixed = function { 2 * Grad(x * 0.5 + 1, y, -z).red - Noisy(z, x, y).gray / 3 }
Show("mixed", Mixed)
#declare Inner = function (a, b, c) { Noisy(a, b, c).blue + a }
#declare Outer = function { Inner(x, y, z) * Grad(y, z, x).green }
Show("nested", Outer)
// functions.inc's own pigment function.
#declare Fhexagon = function { f_hexagon(x * 2, y * 2, z * 2).gray * 0.4 }
Show("f_hexagon", Fhexagon)
// A pigment whose function pattern reads another pigment: the woods' gamma correction.
#declare Gamma = function { pigment { function { pow(Grad(x, y, z).x, 2.2) } } }
#declare Fgamma = function { Gamma(x, y, z).red }
Show("gamma", Fgamma)
