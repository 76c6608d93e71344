// square, triangular and cubic: POV-Ray 3.7.0 takes square and triangular in pigments only,
// so they are read through pigments whose colours are their block numbers; cubic through
// both.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
ShowPigment("square", pigment { square rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0> })
ShowPigment("square_rot", pigment { square rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0> rotate 30 * y scale 0.7 })
ShowPigment("square_default", pigment { square })
ShowPigment("triangular", pigment { triangular rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>, rgb <4, 0, 0>, rgb <5, 0, 0> })
ShowPigment("triangular_scale", pigment { triangular rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>, rgb <4, 0, 0>, rgb <5, 0, 0> scale 0.4 translate 0.1 })
ShowPigment("triangular_default", pigment { triangular })
Show("cubic", function { pattern { cubic } })
Show("cubic_moved", function { pattern { cubic translate <1, -2, 0.5> scale 2 } })
Show("cubic_freq", function { pattern { cubic frequency 2 phase 0.05 } })
ShowPigment("cubic_pigment", pigment { cubic rgb 0, rgb <1, 0, 0>, rgb <2, 0, 0>, rgb <3, 0, 0>, rgb <4, 0, 0>, rgb <5, 0, 0> })
