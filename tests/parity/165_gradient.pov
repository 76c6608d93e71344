// gradient: axis and non-unit vectors (normalised), negative directions, frequency 0,
// negative frequency, phase, transforms.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("gradient_x", function { pattern { gradient x } })
Show("gradient_y", function { pattern { gradient y } })
Show("gradient_z", function { pattern { gradient z } })
Show("gradient_v", function { pattern { gradient <1, 2, -0.5> } })
Show("gradient_big", function { pattern { gradient <3, 0, 4> } })
Show("gradient_neg", function { pattern { gradient -x } })
Show("gradient_small", function { pattern { gradient <0.1, 0.1, 0> } })
Show("gradient_freq0", function { pattern { gradient x frequency 0 } })
Show("gradient_freqneg", function { pattern { gradient y frequency -2 phase 0.3 } })
Show("gradient_scale", function { pattern { gradient x scale 3 translate 0.5 } })
Show("gradient_rot", function { pattern { gradient z rotate <20, 40, 60> } })
ShowPigment("gradient_pigment", pigment { gradient <1, 1, 1> color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
