// bumps per noise_generator 1, 2 (the default), 3: the solid noise at lattice, boundary,
// negative and far points, scaled, with turbulence and the frequency step.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("bumps", function { pattern { bumps } })
Show("bumps_ng1", function { pattern { bumps noise_generator 1 } })
Show("bumps_ng2", function { pattern { bumps noise_generator 2 } })
Show("bumps_ng3", function { pattern { bumps noise_generator 3 } })
Show("bumps_scale_ng1", function { pattern { bumps noise_generator 1 scale 0.3 } })
Show("bumps_scale_ng3", function { pattern { bumps noise_generator 3 scale <0.5, 2, 0.25> rotate 40 * y } })
Show("bumps_turb_ng1", function { pattern { bumps noise_generator 1 turbulence 0.5 octaves 3 } })
Show("bumps_turb_ng3", function { pattern { bumps noise_generator 3 turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6 } })
Show("bumps_freq", function { pattern { bumps frequency 2.5 phase 0.3 } })
ShowPigment("bumps_pigment_ng1", pigment { bumps noise_generator 1 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("bumps_pigment_ng3", pigment { bumps noise_generator 3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
