// spotted per noise_generator 1, 2 (the default), 3: the solid noise at lattice, boundary,
// negative and far points, scaled, with turbulence and the frequency step.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("spotted", function { pattern { spotted } })
Show("spotted_ng1", function { pattern { spotted noise_generator 1 } })
Show("spotted_ng2", function { pattern { spotted noise_generator 2 } })
Show("spotted_ng3", function { pattern { spotted noise_generator 3 } })
Show("spotted_scale_ng1", function { pattern { spotted noise_generator 1 scale 0.3 } })
Show("spotted_scale_ng3", function { pattern { spotted noise_generator 3 scale <0.5, 2, 0.25> rotate 40 * y } })
Show("spotted_turb_ng1", function { pattern { spotted noise_generator 1 turbulence 0.5 octaves 3 } })
Show("spotted_turb_ng3", function { pattern { spotted noise_generator 3 turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6 } })
Show("spotted_freq", function { pattern { spotted frequency 2.5 phase 0.3 } })
ShowPigment("spotted_pigment_ng1", pigment { spotted noise_generator 1 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("spotted_pigment_ng3", pigment { spotted noise_generator 3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
