// radial: the angle around y, on and near the axis, with frequency (its own wrap), phase,
// transforms, turbulence and waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("radial", function { pattern { radial } })
Show("radial_freq", function { pattern { radial frequency 6 } })
Show("radial_phase", function { pattern { radial phase 0.37 } })
Show("radial_fp", function { pattern { radial frequency -3 phase 0.1 } })
Show("radial_rot", function { pattern { radial rotate 90 * x } })
Show("radial_turb", function { pattern { radial turbulence 0.2 } })
Show("radial_sine", function { pattern { radial sine_wave frequency 4 } })
ShowPigment("radial_pigment", pigment { radial frequency 8 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
