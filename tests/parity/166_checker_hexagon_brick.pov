// checker, hexagon and brick: block values on and off their cell faces, brick_size and
// mortar (single precision in POV-Ray: brick_size <1, 0.5, 0.7> mortar 0.1 at <-3e7, 0.25,
// 1e7 + 0.5> is on the mortar's edge), frequency and phase, transforms; pigments with their
// colour lists.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("checker", function { pattern { checker } })
Show("checker_scale", function { pattern { checker scale 0.7 translate <0.1, 0.2, 0.3> } })
Show("checker_freq", function { pattern { checker frequency 3 phase 0.1 } })
Show("hexagon", function { pattern { hexagon } })
Show("hexagon_scale", function { pattern { hexagon scale 0.4 } })
Show("hexagon_rot", function { pattern { hexagon rotate 90 * x scale 2 } })
Show("hexagon_freq", function { pattern { hexagon frequency 1.5 phase 0.2 } })
Show("brick", function { pattern { brick } })
Show("brick_size", function { pattern { brick brick_size <1, 0.5, 0.7> mortar 0.1 } })
Show("brick_mortar", function { pattern { brick mortar 0.01 scale 0.2 } })
Show("brick_size2", function { pattern { brick brick_size <3, 2, 1.5> mortar 0.4 rotate 30 * y } })
Show("brick_freq", function { pattern { brick frequency 2 phase 0.3 } })
ShowPigment("checker_pigment", pigment { checker rgb <1, 0.5, 0> rgb <0, 0.25, 1> })
ShowPigment("hexagon_pigment", pigment { hexagon rgb <1, 0, 0> rgb <0, 1, 0> rgb <0, 0, 1> })
ShowPigment("brick_pigment", pigment { brick rgb 0.9 rgb <0.6, 0.2, 0.1> brick_size <2, 1, 1> mortar 0.2 })
