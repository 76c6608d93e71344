// cells and crackle through function { pattern { } }: POV-Ray's cell random table and hash,
// crackle's nearest three nuclei in each metric, its form, offset and solid, at 40 points.
#version 3.7;
#declare S = seed(7);
#macro Show(Name, F)
  #local I = 0;
  #while (I < 40)
    #local P = <rand(S) * 9 - 4.5, rand(S) * 9 - 4.5, rand(S) * 9 - 4.5>;
    #debug concat(Name, " ", str(F(P.x, P.y, P.z), 0, 9), "\n")
    #local I = I + 1;
  #end
#end
Show("cells", function { pattern { cells } })
Show("cells_scaled", function { pattern { cells scale 0.3 } })
Show("crackle", function { pattern { crackle } })
Show("crackle_m1", function { pattern { crackle metric 1 } })
Show("crackle_m3", function { pattern { crackle metric 3 } })
Show("crackle_m15", function { pattern { crackle metric <1.5, 0, 0> } })
Show("crackle_form", function { pattern { crackle form <1, 0, 0> } })
Show("crackle_form2", function { pattern { crackle form <0.3, 0.4, 0.5> metric 2.5 } })
Show("crackle_offset", function { pattern { crackle offset 0.5 } })
Show("crackle_offset_m1", function { pattern { crackle offset 0.2 metric 1 form <0.5, 0.2, 0.1> } })
Show("crackle_offset_m3", function { pattern { crackle offset 0.3 metric 3 } })
Show("crackle_solid", function { pattern { crackle solid } })
Show("crackle_solid_ng1", function { pattern { crackle solid noise_generator 1 } })
Show("crackle_turb", function { pattern { crackle turbulence 0.4 scale 0.5 } })
Show("crackle_freq", function { pattern { crackle frequency 3 sine_wave } })
#macro ShowColour(Name, F)
  #local I = 0;
  #while (I < 20)
    #local P = <rand(S) * 9 - 4.5, rand(S) * 9 - 4.5, rand(S) * 9 - 4.5>;
    #local C = F(P.x, P.y, P.z);
    #debug concat(Name, " ", vstr(3, <C.red, C.green, C.blue>, " ", 0, 6), "\n")
    #local I = I + 1;
  #end
#end
ShowColour("crackle_pigment", function { pigment { crackle color_map { [0 rgb <1, 0.5, 0>] [0.3 rgb <0, 0, 1>] } } })
ShowColour("cells_pigment", function { pigment { cells } })
