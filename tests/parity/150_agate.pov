// agate: agate_turb, the pattern's octaves/omega/lambda (its scalar turbulence uses them
// without a turbulence keyword), each noise_generator, turbulence, transforms, waves; and pigments.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("agate", function { pattern { agate } })
Show("agate_turb0", function { pattern { agate agate_turb 0 } })
Show("agate_turb2", function { pattern { agate agate_turb 2.5 } })
Show("agate_oct", function { pattern { agate octaves 3 omega 0.7 lambda 2.5 } })
Show("agate_ng1", function { pattern { agate noise_generator 1 } })
Show("agate_ng2", function { pattern { agate noise_generator 2 } })
Show("agate_ng3", function { pattern { agate noise_generator 3 } })
Show("agate_turbv", function { pattern { agate turbulence <0.4, 0.1, 0.2> octaves 4 } })
Show("agate_scale", function { pattern { agate scale <0.3, 2, 1> rotate <10, 20, 30> } })
Show("agate_sine", function { pattern { agate sine_wave frequency 2 phase 0.1 } })
ShowPigment("agate_pigment", pigment { agate agate_turb 0.7 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("agate_default", pigment { agate })
