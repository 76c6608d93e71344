// crackle per form and metric: the nearest three nuclei in metrics 1, 2, 3, fractional and
// large, each form.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("crackle", function { pattern { crackle } })
Show("crackle_m1", function { pattern { crackle metric 1 } })
Show("crackle_m3", function { pattern { crackle metric 3 } })
Show("crackle_m05", function { pattern { crackle metric 0.5 } })
Show("crackle_m15", function { pattern { crackle metric 1.5 } })
Show("crackle_m7", function { pattern { crackle metric 7 } })
Show("crackle_f100", function { pattern { crackle form <1, 0, 0> } })
Show("crackle_f010", function { pattern { crackle form <0, 1, 0> } })
Show("crackle_f001", function { pattern { crackle form <0, 0, 1> } })
Show("crackle_fmix", function { pattern { crackle form <0.3, 0.4, 0.5> metric 2.5 } })
Show("crackle_fneg", function { pattern { crackle form <-0.5, 1.5, -0.2> metric 1 } })
Show("crackle_scale", function { pattern { crackle scale 0.3 rotate 30 * y } })
