// wood: rings around z, pushed by its own turbulence term, waves, each noise_generator.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("wood", function { pattern { wood } })
Show("wood_turb", function { pattern { wood turbulence 0.1 } })
Show("wood_turbv", function { pattern { wood turbulence <0.05, 0.3, 0.5> octaves 3 } })
Show("wood_ramp", function { pattern { wood ramp_wave } })
Show("wood_sine", function { pattern { wood sine_wave turbulence 0.2 lambda 2.5 omega 0.6 } })
Show("wood_ng1", function { pattern { wood turbulence 0.2 noise_generator 1 } })
Show("wood_ng3", function { pattern { wood turbulence 0.2 noise_generator 3 } })
Show("wood_scale", function { pattern { wood scale 0.2 rotate 90 * x frequency 2 } })
ShowPigment("wood_pigment", pigment { wood turbulence 0.1 scale 0.3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
