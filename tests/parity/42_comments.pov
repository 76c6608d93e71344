// Line and block comments, including comments inside expressions.
#version 3.7;
/* a block comment
   over several lines */
#declare A = 1 + /* inline */ 2; // trailing
#debug concat(str(A, 0, 0), "\n")
/* a block with // inside */
#declare B = 10 // comment before the semicolon
;
#debug concat(str(B, 0, 0), "\n")
#debug "not /* a comment */ in a string\n"
#debug "nor // this\n"
/* * stars ** inside */
#debug "end\n"
