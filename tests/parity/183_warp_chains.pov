// Warps chained with transforms: each warp alone after and before a transform, several
// warps with transforms between them, and the classic turbulence after them all.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("order", function { pattern { gradient x scale 0.5 warp { repeat x } rotate 20 * z warp { turbulence 0.3 } translate 0.2 } })
Show("order2", function { pattern { bozo warp { black_hole 0, 2 } scale 1.5 warp { cylindrical } turbulence 0.4 } })
Show("scale_then_repeat", function { pattern { gradient x scale 3 warp { repeat x * 0.8 flip x } } })
Show("repeat_then_scale", function { pattern { gradient x warp { repeat x * 0.8 flip x } scale 3 } })
Show("rot_spherical", function { pattern { gradient y rotate 30 * x warp { spherical } scale 0.5 } })
Show("toroidal_translate", function { pattern { gradient x warp { toroidal major_radius 1.5 } translate <1, 0, 0> rotate 20 * y } })
Show("planar_cubic", function { pattern { bozo warp { planar y, 0.3 } scale 0.7 warp { cubic } } })
Show("bh_turb_repeat", function { pattern { onion warp { black_hole 0, 1.5 } warp { turbulence 0.2 } warp { repeat y * 2 offset x } } })
Show("marble_chain", function { pattern { marble turbulence 0.5 warp { repeat x * 2 } rotate 45 * z } })
Show("wood_chain", function { pattern { wood turbulence 0.2 warp { turbulence 0.3 } scale 0.5 warp { cylindrical } } })
Show("agate_chain", function { pattern { agate warp { repeat z } scale 2 warp { turbulence 0.2 } } })
ShowPigment("chain_pigment", pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } scale 0.5 warp { repeat x flip x } rotate 30 * y warp { black_hole 0, 1.5 } })
