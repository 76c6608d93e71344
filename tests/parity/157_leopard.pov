// leopard: ((sin x + sin y + sin z) / 3)^2, scaled, turbulence, frequency/phase and waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("leopard", function { pattern { leopard } })
Show("leopard_scale", function { pattern { leopard scale 0.2 } })
Show("leopard_turb", function { pattern { leopard turbulence 0.4 scale 0.5 } })
Show("leopard_freq", function { pattern { leopard frequency 3 phase 0.1 } })
Show("leopard_tri", function { pattern { leopard triangle_wave scale <0.3, 0.5, 0.7> } })
ShowPigment("leopard_pigment", pigment { leopard scale 0.3 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
