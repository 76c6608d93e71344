// warp { black_hole }: centre and radius, falloff, strength, inverse, repeat (with its
// turbulence, the pattern random table at each block), type, points inside, outside and at
// the centre.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("bh", function { pattern { gradient x warp { black_hole <0.5, 0, 0.2>, 2 } } })
Show("bh_s", function { pattern { onion warp { black_hole 0, 2.5 strength 0.7 falloff 1.5 } } })
Show("bh_falloff", function { pattern { gradient <1, 1, 0> warp { black_hole <1, 1, 1>, 3 falloff 4 } } })
Show("bh_falloff_small", function { pattern { gradient <1, 1, 0> warp { black_hole <1, 1, 1>, 3 falloff 0.3 } } })
Show("bh_strength", function { pattern { gradient y warp { black_hole 0, 4 strength 3 } } })
Show("bh_inv", function { pattern { bozo warp { black_hole <0, 1, 0>, 1.8 strength 2 inverse } } })
Show("bh_inv_f", function { pattern { gradient x warp { black_hole <0, 0, 0>, 5 falloff 2 inverse } } })
Show("bh_rep", function { pattern { gradient z warp { black_hole <0.5, 0.5, 0.5>, 0.4 repeat <1, 1, 1> } } })
Show("bh_rep_turb", function { pattern { gradient y warp { black_hole <0.3, 0.3, 0.3>, 0.3 repeat <1.2, 1, 1> turbulence <0.2, 0.1, 0.3> } } })
Show("bh_rep_x", function { pattern { gradient <1, 0.5, 0.2> warp { black_hole <1, 0, 0>, 0.8 repeat <2.5, 0, 0> strength 1.5 } } })
Show("bh_type1", function { pattern { gradient x warp { black_hole 0, 2 type 1 } } })
