// slope and aoi read the surface (its normal, the ray): POV-Ray 3.7.0 takes neither in a
// pattern { }, and eval_pigment has no surface, so there both give the value 0 (the colour
// at 0 of their map) everywhere — unless the frequency step moves it (phase). Their traced
// values are compared by image parity 406 and 407.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
ShowPigment("slope", pigment { slope y color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("slope_v", pigment { slope <0.3, 1, 0.2> color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("slope_alt", pigment { slope { y, 0.2, 0.8 altitude z, 0, 2 } color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("slope_phase", pigment { slope y phase 0.3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("aoi", pigment { aoi color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("aoi_phase", pigment { aoi phase 0.6 sine_wave color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
