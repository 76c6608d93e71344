// The object pattern: 1 inside the object and 0 outside, read through function { pattern { } }
// for a sphere, a transformed box, CSG (difference, intersection, an inverse object), and as
// pigments: two colours (outside, inside), one colour (the inside keeps the default green),
// the default blue and green, two pigments, and the pigment's own transform (a colour_map is
// POV-Ray's error here: tests/lang).
#version 3.7;
#declare S = seed(141);
#declare Ball = sphere { 0, 1 }
#declare Brick = box { -1, 1 scale <2, 0.5, 1> rotate 30 * z translate x }
#declare Holed = difference { sphere { 0, 1.5 } cylinder { -2 * y, 2 * y, 0.7 } }
#declare Lens = intersection { sphere { -0.5 * x, 1 } sphere { 0.5 * x, 1 } }
#declare Outside = object { Ball inverse }
#declare FBall = function { pattern { object { Ball } } }
#declare FBrick = function { pattern { object { Brick } } }
#declare FHoled = function { pattern { object { Holed } } }
#declare FLens = function { pattern { object { Lens } } }
#declare FOut = function { pattern { object { Outside } } }
#declare FScaled = function { pattern { object { Ball } scale 2 } }
#macro Show(Name, F)
  #local I = 0;
  #local T = "";
  #while (I < 40)
    #local Q = <rand(S) * 3.2 - 1.6, rand(S) * 3.2 - 1.6, rand(S) * 3.2 - 1.6>;
    #local T = concat(T, str(F(Q.x, Q.y, Q.z), 0, 0));
    #local I = I + 1;
  #end
  #debug concat(Name, " ", T, "\n")
#end
Show("ball", FBall)
Show("brick", FBrick)
Show("holed", FHoled)
Show("lens", FLens)
Show("inverse", FOut)
Show("scaled", FScaled)
#macro ShowPigment(Name, F)
  #local I = 0;
  #while (I < 6)
    #local Q = <rand(S) * 3 - 1.5, rand(S) * 3 - 1.5, rand(S) * 3 - 1.5>;
    #local C = F(Q.x, Q.y, Q.z);
    #debug concat(Name, " ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 3), "\n")
    #local I = I + 1;
  #end
#end
ShowPigment("two", function { pigment { object { Ball rgb <1, 0, 0>, rgb <1, 1, 0> } } })
ShowPigment("one", function { pigment { object { Ball rgb <1, 0, 0> } } })
ShowPigment("default", function { pigment { object { Ball } } })
ShowPigment("moved", function { pigment { object { Ball rgb 0, rgb 1 } translate x } })
ShowPigment("pigments", function { pigment { object { Ball pigment { rgb <0, 0.5, 1> },
                                                     pigment { rgb <1, 0.5, 0> } } } })
