// pigment_pattern { P } as a function's pattern (`function { pattern { pigment_pattern { P } } }`):
// the greyscale of P at the point, in single precision, then the pattern's own frequency, wave,
// turbulence, warps and transforms, at the 72 points of pattern_points.inc; P of several kinds
// (solid, colour maps, block pattern, warped, a pigment function of its own). Not here: a
// pigment_map inside, whose blend is at some points one single-precision step (1.5e-8) from
// POV-Ray's, the order of its weights' float arithmetic; such a step rounds either way at any
// number of decimals.
#version 3.7;
#include "pattern_points.inc"

#declare Map = color_map { [0 rgb <0.1, 0.2, 0.3>] [0.5 rgbf <0.9, 0.4, 0.1, 0.5>] [1 rgb <0.2, 1, 0.6>] }

#declare F1 = function { pattern { pigment_pattern { rgb <0.3, 0.6, 0.9> } } }
Show("solid", F1)
#declare F2 = function { pattern { pigment_pattern { gradient x color_map { Map } } } }
Show("gradient", F2)
#declare F3 = function { pattern { pigment_pattern { bozo color_map { Map } scale 0.4 } } }
Show("bozo", F3)
#declare F4 = function { pattern { pigment_pattern { checker rgb 1 rgb <0.2, 0.5, 0.1> } scale 0.7 } }
Show("checker_scaled", F4)
#declare F5 = function { pattern { pigment_pattern { marble color_map { Map } turbulence 0.6 } frequency 3 phase 0.2 } }
Show("marble_freq", F5)
#declare F6 = function { pattern { pigment_pattern { wood color_map { Map } } sine_wave turbulence 0.2 } }
Show("wood_sine_turb", F6)
#declare F8 = function { pattern { pigment_pattern { hexagon rgb 0.1, rgb 0.5, rgb 0.9 warp { turbulence 0.3 } } rotate y * 30 translate <0.2, 0, -0.1> } }
Show("hexagon_warped", F8)
#declare Inner = function { pattern { leopard scale 0.3 } }
#declare F9 = function { pattern { pigment_pattern { function { Inner(x, y, z) * 2 } color_map { Map } } poly_wave 2 } }
Show("function_inside", F9)
