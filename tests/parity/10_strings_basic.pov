// String literals, escapes, concat and strlen.
#version 3.7;
#declare A = "Hello";
#declare B = "World";
#debug concat(A, ", ", B, "!\n")
#debug concat("len=", str(strlen(A), 0, 0), "\n")
#debug concat("empty len=", str(strlen(""), 0, 0), "\n")
#debug "quote: \"q\" backslash: \\ done\n"
#debug "tab:[\t]\n"
#declare C = concat(A, B, A);
#debug concat(C, " ", str(strlen(C), 0, 0), "\n")
#declare D = concat("single");
#debug concat(D, "\n")
#declare E = "";
#declare E = concat(E, "x");
#declare E = concat(E, "y");
#debug concat("[", E, "]\n")
#debug concat(concat("a", "b"), concat("c", concat("d", "e")), "\n")
