// Every warp through function { pattern { } } and eval-style pigment functions: turbulence,
// repeat (offset, flip), black_hole (strength, falloff, inverse, repeat, turbulence),
// cylindrical, spherical, toroidal, planar (orientation, dist_exp, major_radius), cubic; the
// order of several warps and of the transforms between them, and the classic turbulence after
// them all.
#version 3.7;
#declare S = seed(5);
#macro Show(Name, F)
  #local I = 0;
  #while (I < 30)
    #local P = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
    #debug concat(Name, " ", str(F(P.x, P.y, P.z), 0, 9), "\n")
    #local I = I + 1;
  #end
#end
#macro ShowColour(Name, F)
  #local I = 0;
  #while (I < 20)
    #local P = <rand(S) * 6 - 3, rand(S) * 6 - 3, rand(S) * 6 - 3>;
    #local C = F(P.x, P.y, P.z);
    #debug concat(Name, " ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 6), "\n")
    #local I = I + 1;
  #end
#end
Show("turb", function { pattern { gradient x warp { turbulence 0.5 } } })
Show("turb_oct", function { pattern { bozo warp { turbulence <0.2, 0.6, 0.1> octaves 3 omega 0.7 lambda 2.5 } } })
Show("repeat", function { pattern { gradient x warp { repeat x * 0.7 } } })
Show("repeat_offset", function { pattern { bozo warp { repeat y * 1.3 offset <0.4, 0, 1.1> } } })
Show("repeat_flip", function { pattern { gradient <1, 1, 0> warp { repeat x * 1.1 flip <1, 0, 1> } } })
Show("repeat_flip_y", function { pattern { gradient <0.3, 1, 0.2> warp { repeat y * 0.9 flip y offset x * 0.3 } } })
Show("black_hole", function { pattern { gradient x warp { black_hole <0.5, 0, 0.2>, 2 } } })
Show("black_hole_s", function { pattern { onion warp { black_hole 0, 2.5 strength 0.7 falloff 1.5 } } })
Show("black_hole_inv", function { pattern { bozo warp { black_hole <0, 1, 0>, 1.8 strength 2 inverse } } })
Show("black_hole_rep", function { pattern { gradient z warp { black_hole <0.5, 0.5, 0.5>, 0.4 repeat <1, 1, 1> } } })
Show("black_hole_unc", function { pattern { gradient y warp { black_hole <0.3, 0.3, 0.3>, 0.3 repeat <1.2, 1, 1> turbulence <0.2, 0.1, 0.3> } } })
Show("black_hole_type1", function { pattern { gradient x warp { black_hole 0, 2 type 1 } } })
Show("cylindrical", function { pattern { gradient x warp { cylindrical } } })
Show("cylindrical_or", function { pattern { bozo warp { cylindrical orientation <1, 1, 0> dist_exp 1 } } })
Show("cylindrical_de", function { pattern { gradient <1, 0.5, 0.2> warp { cylindrical dist_exp 0.5 } } })
Show("spherical", function { pattern { gradient y warp { spherical } } })
Show("spherical_or", function { pattern { gradient <1, 1, 1> warp { spherical orientation y dist_exp 1.5 } } })
Show("toroidal", function { pattern { gradient x warp { toroidal } } })
Show("toroidal_r", function { pattern { gradient <1, 1, 0> warp { toroidal major_radius 2 dist_exp 1 orientation x } } })
Show("planar", function { pattern { bozo warp { planar } } })
Show("planar_or", function { pattern { bozo warp { planar <0, 1, 1>, 0.7 } } })
Show("cubic", function { pattern { gradient <1, 1, 0> warp { cubic } } })
Show("order", function { pattern { gradient x scale 0.5 warp { repeat x } rotate 20 * z warp { turbulence 0.3 } translate 0.2 } })
Show("order2", function { pattern { bozo warp { black_hole 0, 2 } scale 1.5 warp { cylindrical } turbulence 0.4 } })
Show("marble_warp", function { pattern { marble turbulence 0.5 warp { repeat x * 2 } } })
Show("wood_warp", function { pattern { wood turbulence 0.2 warp { turbulence 0.3 } } })
ShowColour("pigment_warp", function { pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } scale 0.5 warp { repeat x flip x } rotate 30 * y warp { black_hole 0, 1.5 } } })
ShowColour("checker_warp", function { pigment { checker rgb 1, rgb 0 warp { turbulence 0.4 } } })
