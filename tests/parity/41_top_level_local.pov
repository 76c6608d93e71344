// #local at file level behaves like #declare; redeclaration can change a value's type.
#version 3.7;
#local A = 5;
#debug concat("A ", str(A, 0, 0), "\n")
#declare A = A + 1;
#debug concat("A ", str(A, 0, 0), "\n")
#declare V = 3;
#declare V = <1, 2, 3>;
#debug concat("V ", vstr(3, V, " ", 0, 0), "\n")
#declare V = "now a string";
#debug concat("V ", V, "\n")
#declare Case = 1;
#declare case_ = 2;
#declare CASE = 3;
#debug concat(str(Case, 0, 0), str(case_, 0, 0), str(CASE, 0, 0), "\n")
#declare _under_score9 = 9;
#debug concat(str(_under_score9, 0, 0), "\n")
