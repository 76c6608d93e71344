// cells: one table value per unit cube, on and off the cube faces, far cubes, scaled, with
// turbulence and the frequency step.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("cells", function { pattern { cells } })
Show("cells_scale", function { pattern { cells scale 0.3 } })
Show("cells_moved", function { pattern { cells translate <0.5, -0.25, 0.125> rotate 15 * z } })
Show("cells_turb", function { pattern { cells turbulence 0.5 } })
Show("cells_freq", function { pattern { cells frequency 3 phase 0.2 } })
Show("cells_scallop", function { pattern { cells scallop_wave } })
ShowPigment("cells_pigment", pigment { cells color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("cells_default", pigment { cells })
