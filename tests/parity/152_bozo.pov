// bozo per noise_generator 1, 2 (the default), 3: the solid noise at lattice, boundary,
// negative and far points, scaled, with turbulence and the frequency step.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("bozo", function { pattern { bozo } })
Show("bozo_ng1", function { pattern { bozo noise_generator 1 } })
Show("bozo_ng2", function { pattern { bozo noise_generator 2 } })
Show("bozo_ng3", function { pattern { bozo noise_generator 3 } })
Show("bozo_scale_ng1", function { pattern { bozo noise_generator 1 scale 0.3 } })
Show("bozo_scale_ng3", function { pattern { bozo noise_generator 3 scale <0.5, 2, 0.25> rotate 40 * y } })
Show("bozo_turb_ng1", function { pattern { bozo noise_generator 1 turbulence 0.5 octaves 3 } })
Show("bozo_turb_ng3", function { pattern { bozo noise_generator 3 turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6 } })
Show("bozo_freq", function { pattern { bozo frequency 2.5 phase 0.3 } })
ShowPigment("bozo_pigment_ng1", pigment { bozo noise_generator 1 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("bozo_pigment_ng3", pigment { bozo noise_generator 3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
