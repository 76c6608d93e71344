// ripples: POV-Ray's wave sources (ten by default); the frequency and phase act inside the
// formula and again in the frequency step; scaled, moved, turbulence, waves. Then
// global_settings number_of_waves 3, 1 and 25: POV-Ray 3.7.0 sets its sources up for the render
// only, so a function evaluated while the scene is read still sums the default ten (these print
// the values above), as nsc's do (nsc ignores number_of_waves, with a warning, also when it
// renders).
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("ripples", function { pattern { ripples } })
Show("ripples_freq", function { pattern { ripples frequency 2.5 } })
Show("ripples_phase", function { pattern { ripples phase 0.35 } })
Show("ripples_fp", function { pattern { ripples frequency 0.7 phase 0.8 } })
Show("ripples_freq_neg", function { pattern { ripples frequency -1.5 phase 0.2 } })
Show("ripples_scale", function { pattern { ripples scale 0.1 translate <0.5, 0, -0.5> } })
Show("ripples_turb", function { pattern { ripples turbulence 0.3 frequency 2 } })
Show("ripples_tri", function { pattern { ripples triangle_wave frequency 3 } })
ShowPigment("ripples_pigment", pigment { ripples frequency 4 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
global_settings { number_of_waves 3 }
Show("ripples_nw3", function { pattern { ripples } })
Show("ripples_nw3_fp", function { pattern { ripples frequency 2.5 phase 0.3 } })
global_settings { number_of_waves 1 }
Show("ripples_nw1", function { pattern { ripples } })
Show("ripples_nw1_fp", function { pattern { ripples frequency 2.5 phase 0.3 } })
global_settings { number_of_waves 25 }
Show("ripples_nw25", function { pattern { ripples } })
Show("ripples_nw25_fp", function { pattern { ripples frequency 2.5 phase 0.3 } })
ShowPigment("ripples_nw25_pigment", pigment { ripples frequency 4 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
