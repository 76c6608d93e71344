// A macro may stand for several of a vector's components (its tokens are pasted there), and
// so may directives. (Not in an array initialiser: POV-Ray 3.7 reads one value per element.)
#version 3.7;
#macro XY() 1, 2 #end
#macro Three(F) F, F + 1, F + 2 #end
#macro Pt(I) <I, 2 * I, 0> #end
#declare V = <XY(), 3>;
#debug concat("V = ", vstr(3, V, ", ", 0, 1), "\n")
#declare C = rgb <Three(0.25)>;
#debug concat("C = ", vstr(3, C, ", ", 0, 2), "\n")
#declare W = <0, Three(5), 9>;
#debug concat("W = ", vstr(5, W, ", ", 0, 0), "\n")
#declare D = <#for (I, 1, 4) I * I, #end 0>;
#debug concat("D = ", vstr(5, D, " ", 0, 0), "\n")
#declare P = Pt(3) + <1, 1, 1>;
#debug concat("P = ", vstr(3, P, ", ", 0, 0), "\n")
