// warp { repeat }: each axis, negative and fractional widths, offset, flip on and off the
// repeat axis, on slab boundaries.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("repeat_x", function { pattern { gradient x warp { repeat x } } })
Show("repeat_x07", function { pattern { gradient x warp { repeat x * 0.7 } } })
Show("repeat_y", function { pattern { gradient <0.3, 1, 0.2> warp { repeat y * 1.3 } } })
Show("repeat_z", function { pattern { bozo warp { repeat z * 2.5 } } })
Show("repeat_neg", function { pattern { gradient x warp { repeat -x * 1.5 } } })
Show("repeat_offset", function { pattern { bozo warp { repeat y * 1.3 offset <0.4, 0, 1.1> } } })
Show("repeat_flip", function { pattern { gradient <1, 1, 0> warp { repeat x * 1.1 flip <1, 0, 1> } } })
Show("repeat_flip_y", function { pattern { gradient <0.3, 1, 0.2> warp { repeat y * 0.9 flip y offset x * 0.3 } } })
Show("repeat_flip_z", function { pattern { onion warp { repeat z flip <0, 1, 1> offset <0.5, 0.25, 0> } } })
Show("repeat_two", function { pattern { gradient <1, 1, 1> warp { repeat x * 2 } warp { repeat z * 1.5 flip x } } })
ShowPigment("repeat_pigment", pigment { gradient x color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } warp { repeat x * 0.5 flip x } })
