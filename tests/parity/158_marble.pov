// marble: x plus its own turbulence term (the classic turbulence does not move the point),
// its default triangle wave and the others, octaves/omega/lambda, each noise_generator.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("marble", function { pattern { marble } })
Show("marble_turb", function { pattern { marble turbulence 0.8 } })
Show("marble_turbv", function { pattern { marble turbulence <0.5, 2, 3> } })
Show("marble_oct", function { pattern { marble turbulence 1 octaves 2 omega 0.8 lambda 3 } })
Show("marble_ramp", function { pattern { marble ramp_wave turbulence 0.5 } })
Show("marble_sine", function { pattern { marble sine_wave turbulence 0.5 frequency 0.5 } })
Show("marble_ng1", function { pattern { marble turbulence 0.7 noise_generator 1 } })
Show("marble_ng3", function { pattern { marble turbulence 0.7 noise_generator 3 } })
Show("marble_rot", function { pattern { marble turbulence 0.4 rotate <0, 30, 60> scale 0.7 } })
ShowPigment("marble_pigment", pigment { marble turbulence 0.6 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
