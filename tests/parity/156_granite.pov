// granite: six octaves of folded noise, per noise_generator, scaled, with turbulence.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("granite", function { pattern { granite } })
Show("granite_ng1", function { pattern { granite noise_generator 1 } })
Show("granite_ng2", function { pattern { granite noise_generator 2 } })
Show("granite_ng3", function { pattern { granite noise_generator 3 } })
Show("granite_scale", function { pattern { granite scale 0.2 } })
Show("granite_turb", function { pattern { granite turbulence 0.3 noise_generator 1 } })
Show("granite_freq", function { pattern { granite frequency 3 phase 0.5 scallop_wave } })
ShowPigment("granite_pigment", pigment { granite color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
