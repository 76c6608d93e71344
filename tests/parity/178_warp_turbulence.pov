// warp { turbulence }: scalar and vector amounts, its own octaves, omega and lambda, per
// noise_generator, on marble and wood too (their classic turbulence is not moved), and
// twice in a row.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("wturb", function { pattern { gradient x warp { turbulence 0.5 } } })
Show("wturb_v", function { pattern { gradient <1, 1, 1> warp { turbulence <0.2, 0.6, 0.1> } } })
Show("wturb_oct", function { pattern { bozo warp { turbulence 0.4 octaves 3 omega 0.7 lambda 2.5 } } })
Show("wturb_oct1", function { pattern { gradient y warp { turbulence 0.8 octaves 1 } } })
Show("wturb_ng1", function { pattern { gradient x noise_generator 1 warp { turbulence 0.5 } } })
Show("wturb_ng3", function { pattern { gradient x noise_generator 3 warp { turbulence 0.5 } } })
Show("wturb_marble", function { pattern { marble warp { turbulence 0.5 } } })
Show("wturb_wood", function { pattern { wood turbulence 0.1 warp { turbulence 0.3 } } })
Show("wturb_twice", function { pattern { gradient x warp { turbulence 0.3 } warp { turbulence <0.1, 0.5, 0.2> octaves 2 } } })
Show("wturb_and_classic", function { pattern { gradient z warp { turbulence 0.3 } turbulence 0.2 } })
