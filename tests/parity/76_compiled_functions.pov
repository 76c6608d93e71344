// Functions compiled where they are declared: captured identifiers, the operators and
// comparisons of function syntax (exact, unlike the scene language's `=`), every math built-in,
// nested calls, internal functions, and #local functions.
#include "functions.inc"
#declare A = 2;
#declare F = function { x * A + y * 10 + z * 100 }
#declare A = 5;
#debug concat(str(F(1, 2, 3), 0, 6), "\n")
#declare G = function (a, b) { F(a, b, 0) * 2 + (a < b) + (a = b) }
#debug concat(str(G(1, 2), 0, 6), " ", str(G(2, 2), 0, 6), "\n")
#declare H = function { select(x, -1, 0, 1) + max(x, y, z) + min(1, 2) + pow(2, 3) + abs(-3)
                        + mod(7, 3) + int(-2.5) + floor(-2.5) + ceil(2.1) + degrees(pi)
                        + radians(180) + sqrt(16) + ln(1) + log(100) + exp(0) }
#debug concat(str(H(1, 2, 3), 0, 9), " ", str(H(0, 0, 0), 0, 9), " ", str(H(-1, 0, 0), 0, 9), "\n")
#declare Sel3 = function { select(x, y, z) }
#debug concat(str(Sel3(-1, 2, 3), 0, 1), str(Sel3(0, 2, 3), 0, 1), str(Sel3(1, 2, 3), 0, 1), "\n")
#declare Logic = function { (x & y) + 10 * (x | z) + 100 * (x & z) }
#debug concat(str(Logic(1, 0, 0), 0, 0), " ", str(Logic(1, 1, 0), 0, 0), " ", str(Logic(0, 0, 1), 0, 0), "\n")
#declare W = function { sin(x) * cos(y) + atan2(x, y) + tan(z) + sinh(x) + cosh(x) + tanh(x)
                        + asin(0.5) + acos(0.5) + atan(x) + asinh(x) + acosh(2) + atanh(0.5) }
#debug concat(str(W(0.3, 0.7, 0.2), 0, 12), "\n")
#declare D = function { x / y + div(7, 2) + (x <= y) + (x >= y) + (x != y) - -x }
#debug concat(str(D(1, 4, 0), 0, 12), "\n")
#declare Eq = function { (x = y) + 10 * (x <= y) + 100 * (x >= y) + 1000 * (x != y) }
#debug concat(str(Eq(1, 1 + 1e-12, 0), 0, 1), " ", str(Eq(1, 1, 0), 0, 1), "\n")
#local Lo = function (p) { p * 3 }
#debug concat(str(Lo(2), 0, 1), "\n")
#declare Chain = function { Lo(F(x, y, z)) + G(x, y) }
#debug concat(str(Chain(0.5, -1, 2), 0, 9), "\n")
#debug concat(str(f_r(3, 4, 12), 0, 9), " ", str(f_sphere(3, 4, 0, 1), 0, 9), "\n")
#declare Konst = function { pi * clock + 7 }
#debug concat(str(Konst(0, 0, 0), 0, 9), "\n")
#macro Scaled(Fn, K) function { Fn(x, y, z) * K } #end
#declare Big = Scaled(F, 10)
#debug concat(str(Big(1, 1, 1), 0, 3), "\n")
#declare Renamed = function (x, y, z, extra) { x + extra }
#debug concat(str(Renamed(1, 2, 3, 4), 0, 3), "\n")
