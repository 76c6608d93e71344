// Built-in constants: pi true false on off yes no x y z t u v.
#version 3.7;
#debug concat("pi ", str(pi, 0, 15), "\n")
#debug concat("true ", str(true, 0, 0), " false ", str(false, 0, 0), "\n")
#debug concat("on ", str(on, 0, 0), " off ", str(off, 0, 0), "\n")
#debug concat("yes ", str(yes, 0, 0), " no ", str(no, 0, 0), "\n")
#debug concat("x <", vstr(3, x, ",", 0, 0), ">\n")
#debug concat("y <", vstr(3, y, ",", 0, 0), ">\n")
#debug concat("z <", vstr(3, z, ",", 0, 0), ">\n")
#debug concat("t <", vstr(4, t, ",", 0, 0), ">\n")
#debug concat("u <", vstr(2, u, ",", 0, 0), ">\n")
#debug concat("v <", vstr(2, v, ",", 0, 0), ">\n")
#if (on & yes & true & !off & !no & !false)
  #debug "booleans consistent\n"
#end
#debug concat(str(2 * pi, 0, 10), "\n")
