// pigment_map and block patterns of pigments through functions.inc's eval_pigment(): the entry
// pigments evaluated at the map pattern's point (after its transforms and turbulence) and
// mixed by the map; checker, hexagon and brick of pigments; average; nested maps.
#version 3.7;
#include "functions.inc"

#declare Points = array[6] {<0.3, -1.2, 2.5>, <-2.7, 0.45, 1.3>, <5.1, 3.3, -0.8>,
                            <0.9, 0.2, -1.7>, <0.25, 0.5, 0.75>, <0.5, 0.1, 0.2>}
#macro Show(Name, P)
    #for (I, 0, 5)
        #local C = eval_pigment(P, Points[I]);
        #debug concat(Name, " ", str(I, 0, 0), " ", vstr(5, C, ",", 0, 6), "\n")
    #end
#end

#declare Ramp = pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgbf <0, 0, 1, 0.5>] } }
#declare Spots = pigment { bozo color_map { [0 rgb 0.2] [1 rgbt <1, 1, 0, 0.3>] } scale 0.5 }
#declare Solid = pigment { rgb <0.1, 0.6, 0.3> }

Show("map", pigment { gradient x pigment_map { [0 Ramp] [1 Spots] } })
Show("map_body", pigment { gradient x pigment_map { [0.2 rgb <1, 1, 0>] [0.5 wood scale 0.2] [0.8 Solid] } })
Show("map_scaled", pigment { gradient x pigment_map { [0 Ramp] [1 Spots] } scale 2 rotate 30 })
Show("map_turb", pigment { gradient x pigment_map { [0 Ramp] [1 Spots] } turbulence 0.4 })
Show("map_step", pigment { gradient z pigment_map { [0.5 Ramp] [0.5 Solid] } })
Show("map_one", pigment { gradient z pigment_map { [0.5 Spots] } })
#declare Inner = pigment { gradient x pigment_map { [0 Ramp] [1 Spots] } scale 0.3 }
Show("map_nested", pigment { gradient y pigment_map { [0 Solid] [1 Inner] } })
#declare M = pigment_map { [0 Ramp] [0.6 Solid] [1 Spots] }
Show("map_declared", pigment { spherical pigment_map { M } scale 3 })
Show("checker", pigment { checker pigment { Ramp } pigment { Spots } })
Show("checker_mixed", pigment { checker pigment { rgb <1, 0.5, 0> } pigment { Spots } scale 0.7 })
Show("hexagon", pigment { hexagon pigment { Ramp } pigment { Solid } pigment { Spots } })
Show("hexagon_two", pigment { hexagon pigment { Ramp } pigment { Solid } })
Show("brick", pigment { brick pigment { Solid } pigment { Ramp } scale 0.3 })
Show("average", pigment { average pigment_map { [1 Ramp] [2 Spots] [0.5 Solid] } })
Show("average_scaled", pigment { average pigment_map { [1 Ramp] [1 Spots] } scale 0.5 })
// aoi has no surface here: its value is 0, as POV-Ray's without an intersection.
Show("aoi", pigment { aoi color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } })
Show("slope", pigment { slope { y, 0.2, 0.9 } color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } })
// An average map's entries may leave their value out: weight 1.
Show("average_unweighted", pigment { average pigment_map { [Ramp] [Spots] [2 Solid] } })
// pigment_pattern: a pigment's greyscale (filter and transmit not counted, unclamped) as the
// pattern's value, evaluated after the outer pigment's transforms.
#declare Bright = pigment { gradient x color_map { [0 rgb 0] [1 rgb <2, 1, 0.5>] } }
Show("pigment_pattern", pigment { pigment_pattern { Bright } color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } })
Show("pigment_pattern_ft", pigment { pigment_pattern { rgbft <0.2, 0.4, 0.6, 0.5, 0.3> } })
Show("pigment_pattern_map", pigment { pigment_pattern { Spots } scale 2 pigment_map { [0 Ramp] [1 Solid] } })
