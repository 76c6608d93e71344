// The classic turbulence: scalar and vector amounts, octaves 1 to 10 (and beyond, clamped),
// omega, lambda, each noise_generator, on gradient, bozo and onion.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("turb", function { pattern { gradient x turbulence 0.5 } })
Show("turb_v", function { pattern { gradient <1, 1, 0> turbulence <0.2, 0.8, 0.4> } })
Show("turb_oct1", function { pattern { gradient x turbulence 0.5 octaves 1 } })
Show("turb_oct3", function { pattern { gradient x turbulence 0.5 octaves 3 } })
Show("turb_oct10", function { pattern { gradient x turbulence 0.5 octaves 10 } })
Show("turb_omega", function { pattern { gradient y turbulence 0.6 omega 0.9 } })
Show("turb_omega_small", function { pattern { gradient y turbulence 0.6 omega 0.1 } })
Show("turb_lambda", function { pattern { gradient z turbulence 0.6 lambda 3.5 } })
Show("turb_lambda1", function { pattern { gradient z turbulence 0.6 lambda 1 } })
Show("turb_all", function { pattern { bozo turbulence <0.3, 0.2, 0.1> octaves 4 omega 0.6 lambda 2.5 } })
Show("turb_ng1", function { pattern { onion turbulence 0.4 noise_generator 1 } })
Show("turb_ng2", function { pattern { onion turbulence 0.4 noise_generator 2 } })
Show("turb_ng3", function { pattern { onion turbulence 0.4 noise_generator 3 } })
Show("turb_scaled", function { pattern { gradient x turbulence 0.3 scale 0.2 rotate 30 * z } })
Show("turb_big", function { pattern { gradient x turbulence 5 } })
