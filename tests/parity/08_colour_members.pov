// Colour construction and member access (red green blue filter transmit).
#version 3.7;
#macro C5(L, A) #debug concat(L, " <", vstr(5, A, ", ", 0, 3), ">\n") #end
#declare C1 = rgb <1, 0.5, 0.25>;
C5("rgb", C1)
#declare C2 = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;
C5("rgbft", C2)
#debug concat(str(C2.red, 0, 3), " ", str(C2.green, 0, 3), " ", str(C2.blue, 0, 3), " ",
              str(C2.filter, 0, 3), " ", str(C2.transmit, 0, 3), "\n")
#declare C3 = color red 1 green 0.5;
C5("red green", C3)
#declare C4 = rgbf <1, 1, 1, 0.5>;
C5("rgbf", C4)
#declare C5v = rgbt <0.2, 0.4, 0.6, 0.8>;
C5("rgbt", C5v)
#declare C6 = rgb 0.5;
C5("rgb float", C6)
#declare C7 = color rgb <1, 0, 0> filter 0.3;
C5("filter", C7)
#declare C8 = color rgb <0, 1, 0> transmit 0.7;
C5("transmit", C8)
#declare C9 = color C1 blue 1;
C5("override", C9)
#declare C10 = C1 * 2;
C5("scaled", C10)
#declare C11 = C1 + C2;
C5("sum", C11)
#debug concat(str(C11.x, 0, 3), " ", str(C11.t, 0, 3), "\n")
