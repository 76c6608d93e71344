// vstr(dims, vector, separator, width, precision).
#version 3.7;
#debug concat(vstr(2, <1,2,3>, " ", 0, 1), "\n")
#debug concat(vstr(3, <1,2,3>, ",", 0, 0), "\n")
#debug concat(vstr(4, <1,2,3>, " ", 0, 1), "\n")
#debug concat(vstr(3, <1,2,3>, "", 5, 1), "\n")
#debug concat(vstr(3, <1.5,-2.25,3>, " ; ", -6, 2), "\n")
#debug concat(vstr(3, <1/3,2/3,1>, ",", 0, -1), "\n")
#debug concat(vstr(5, <1,2,3,4,5>, "/", 0, 0), "\n")
#debug concat(vstr(3, 7, ",", 0, 0), "\n")
#debug concat(vstr(2, <0.5, 0.25>, ", ", 8, 3), "\n")
#debug concat(vstr(4, <1,2,3,4>, "-", 0, 2), "\n")
