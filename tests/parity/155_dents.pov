// dents per noise_generator 1, 2 (the default), 3: the solid noise at lattice, boundary,
// negative and far points, scaled, with turbulence and the frequency step.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("dents", function { pattern { dents } })
Show("dents_ng1", function { pattern { dents noise_generator 1 } })
Show("dents_ng2", function { pattern { dents noise_generator 2 } })
Show("dents_ng3", function { pattern { dents noise_generator 3 } })
Show("dents_scale_ng1", function { pattern { dents noise_generator 1 scale 0.3 } })
Show("dents_scale_ng3", function { pattern { dents noise_generator 3 scale <0.5, 2, 0.25> rotate 40 * y } })
Show("dents_turb_ng1", function { pattern { dents noise_generator 1 turbulence 0.5 octaves 3 } })
Show("dents_turb_ng3", function { pattern { dents noise_generator 3 turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6 } })
Show("dents_freq", function { pattern { dents frequency 2.5 phase 0.3 } })
ShowPigment("dents_pigment_ng1", pigment { dents noise_generator 1 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("dents_pigment_ng3", pigment { dents noise_generator 3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
