// square, triangular, cubic and quilted at 60 points each: cubic and quilted through
// function { pattern { } }, square and triangular (which POV-Ray 3.7.0 does not take in a
// pattern { }) through the red of a pigment whose colours are their block numbers.
#version 3.7;
#declare S = seed(11);
#macro Show(Name, F)
  #local I = 0;
  #while (I < 60)
    #local P = <rand(S) * 12 - 6, rand(S) * 12 - 6, rand(S) * 12 - 6>;
    #debug concat(Name, " ", str(F(P.x, P.y, P.z), 0, 9), "\n")
    #local I = I + 1;
  #end
#end
#macro ShowPigment(Name, F)
  #local I = 0;
  #while (I < 60)
    #local P = <rand(S) * 12 - 6, rand(S) * 12 - 6, rand(S) * 12 - 6>;
    #debug concat(Name, " ", str(F(P.x, P.y, P.z).red, 0, 9), "\n")
    #local I = I + 1;
  #end
#end
#declare C4 = array[4] {rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>}
ShowPigment("square", function { pigment { square C4[0], C4[1], C4[2], C4[3] } })
ShowPigment("square_rot", function { pigment { square C4[0], C4[1], C4[2], C4[3] rotate 30 * y scale 0.7 } })
ShowPigment("square_default", function { pigment { square } })
ShowPigment("triangular", function { pigment { triangular rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>, rgb <4, 0, 0>, rgb <5, 0, 0> } })
ShowPigment("triangular_scale", function { pigment { triangular rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>, rgb <4, 0, 0>, rgb <5, 0, 0> scale 0.4 } })
ShowPigment("cubic_pigment", function { pigment { cubic } })
Show("cubic", function { pattern { cubic } })
Show("cubic_moved", function { pattern { cubic translate <1, -2, 0.5> } })
Show("quilted", function { pattern { quilted } })
Show("quilted_c", function { pattern { quilted control0 0.2 control1 0.8 } })
Show("quilted_c2", function { pattern { quilted control0 -1 control1 2.5 scale 0.6 } })
Show("quilted_freq", function { pattern { quilted frequency 2 } })
