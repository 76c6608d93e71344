// The conditional operator and its nesting.
#version 3.7;
#declare A = 5;
#debug concat(str((A > 3 ? 10 : 20), 0, 0), "\n")
#debug concat(str((A < 3 ? 10 : 20), 0, 0), "\n")
#debug concat(str((A > 3 ? (A > 4 ? 1 : 2) : 3), 0, 0), "\n")
#debug concat(str(1 + (0 ? 5 : 7) * 2, 0, 0), "\n")
#declare B = (A = 5 ? 100 : -100);
#debug concat(str(B, 0, 0), "\n")
#declare V = (A > 0 ? <1,2,3> : <4,5,6>);
#debug concat(vstr(3, V, ",", 0, 0), "\n")
