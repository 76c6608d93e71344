// warp { planar } (its default and given orientation and distance) and warp { cubic }.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("planar", function { pattern { bozo warp { planar } } })
Show("planar_or", function { pattern { bozo warp { planar <0, 1, 1>, 0.7 } } })
Show("planar_x", function { pattern { gradient <1, 1, 1> warp { planar x, 2 } } })
Show("planar_y", function { pattern { gradient <1, 1, 1> warp { planar y, -0.5 } } })
Show("cubic", function { pattern { gradient <1, 1, 0> warp { cubic } } })
Show("cubic_bozo", function { pattern { bozo scale 0.3 warp { cubic } } })
Show("cubic_onion", function { pattern { onion warp { cubic } } })
