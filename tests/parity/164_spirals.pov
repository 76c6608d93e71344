// spiral1 and spiral2: arms, the default triangle wave and others, their own turbulence
// term, transforms.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("spiral1", function { pattern { spiral1 2 } })
Show("spiral1_5", function { pattern { spiral1 5 } })
Show("spiral1_neg", function { pattern { spiral1 -3 } })
Show("spiral1_turb", function { pattern { spiral1 3 turbulence 0.4 } })
Show("spiral1_ramp", function { pattern { spiral1 4 ramp_wave scale 0.5 } })
Show("spiral2", function { pattern { spiral2 2 } })
Show("spiral2_7", function { pattern { spiral2 7 frequency 2 phase 0.2 } })
Show("spiral2_turb", function { pattern { spiral2 3 turbulence <0.3, 0.1, 0.1> octaves 3 rotate 45 * x } })
ShowPigment("spiral1_pigment", pigment { spiral1 3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("spiral2_pigment", pigment { spiral2 5 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
