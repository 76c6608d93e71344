// waves: POV-Ray's wave sources (ten by default); the frequency and phase act inside the
// formula and again in the frequency step; scaled, moved, turbulence, waves. Then
// global_settings number_of_waves 3, 1 and 25: POV-Ray 3.7.0 sets its sources up for the render
// only, so a function evaluated while the scene is read still sums the default ten (these print
// the values above), as nsc's do (nsc ignores number_of_waves, with a warning, also when it
// renders).
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("waves", function { pattern { waves } })
Show("waves_freq", function { pattern { waves frequency 2.5 } })
Show("waves_phase", function { pattern { waves phase 0.35 } })
Show("waves_fp", function { pattern { waves frequency 0.7 phase 0.8 } })
Show("waves_freq_neg", function { pattern { waves frequency -1.5 phase 0.2 } })
Show("waves_scale", function { pattern { waves scale 0.1 translate <0.5, 0, -0.5> } })
Show("waves_turb", function { pattern { waves turbulence 0.3 frequency 2 } })
Show("waves_tri", function { pattern { waves triangle_wave frequency 3 } })
ShowPigment("waves_pigment", pigment { waves frequency 4 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
global_settings { number_of_waves 3 }
Show("waves_nw3", function { pattern { waves } })
Show("waves_nw3_fp", function { pattern { waves frequency 2.5 phase 0.3 } })
global_settings { number_of_waves 1 }
Show("waves_nw1", function { pattern { waves } })
Show("waves_nw1_fp", function { pattern { waves frequency 2.5 phase 0.3 } })
global_settings { number_of_waves 25 }
Show("waves_nw25", function { pattern { waves } })
Show("waves_nw25_fp", function { pattern { waves frequency 2.5 phase 0.3 } })
ShowPigment("waves_nw25_pigment", pigment { waves frequency 4 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
