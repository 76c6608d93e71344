// function { pattern { ... } }: a pattern's value at (x, y, z), with its transforms and its own
// noise_generator, called while the scene is parsed.
#declare Bozo = function { pattern { bozo } }
#declare Spotted = function { pattern { spotted scale 0.3 } }
#declare Bumps = function { pattern { bumps scale <1, 2, 3> rotate 30 * y translate 0.5 } }
#declare Gen1 = function { pattern { bozo noise_generator 1 } }
#declare Gen3 = function { pattern { bozo noise_generator 3 } }
#macro Row(F)
  #local I = 0;
  #while (I < 6)
    #local P = <I * 0.731 - 2.2, I * I * 0.173 - 0.4, 1.9 - I * 0.417>;
    #debug concat(str(F(P.x, P.y, P.z), 0, 12), " ")
    #local I = I + 1;
  #end
  #debug "\n"
#end
Row(Bozo)
Row(Spotted)
Row(Bumps)
Row(Gen1)
Row(Gen3)
#declare Scaled = function { Bozo(x * 2, y, z) * 0.5 + Bumps(x, y, z) }
Row(Scaled)
