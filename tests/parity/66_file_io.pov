// #fopen, #write, #read, #fclose: what #write prints for floats, vectors and strings, what
// #read gives back, append, and the end of a file undefining its identifier.
#version 3.7;
#fopen Out "parity_io.txt" write
#write (Out, "\"first\", ", 2.5, ", ", <1, 2, 3>, ", ", -4, ",\n")
#write (Out, 1/3, ",", 123456789, ",", 1e-7, ",", 1.5e300, ",", 100000, ",", 1000000, ",\n")
#write (Out, <0.5, 1/3>, ",", <1, 2, 3, 4, 5>, ",", "\"last\"\n")
#fclose Out
#fopen Out "parity_io.txt" append
#write (Out, ",", 42, "\n")
#fclose Out
#fopen In "parity_io.txt" read
#read (In, S, F, V, N)
#debug concat(S, " ", str(F, 0, 3), " ", vstr(3, V, ",", 0, 1), " ", str(N, 0, 0), "\n")
#read (In, A, B, C, D, E, G)
#debug concat(str(A, 0, 6), " ", str(B, 0, 0), " ", str(C, 0, 9), " ", str(E, 0, 0), "\n")
#read (In, V2, V5, S2)
#debug concat(vstr(2, V2, ",", 0, 6), " ", vstr(5, V5, ",", 0, 0), " ", S2, "\n")
#declare Count = 0;
#while (defined(In))
  #read (In, Item)
  #declare Count = Count + 1;
  #debug concat(str(Count, 0, 0), " ", str(defined(In), 0, 0), "\n")
#end
#debug concat("last item: ", str(Item, 0, 0), "\n")
#fclose In
#fclose In
#debug concat("In defined: ", str(defined(In), 0, 0), "\n")
// A file written and then included, as strings.inc's Parse_String does.
#fopen Code "parity_code.inc" write
#write (Code, "#declare FromFile = 6 * 7;\n")
#fclose Code
#include "parity_code.inc"
#debug concat("FromFile = ", str(FromFile, 0, 0), "\n")
