// warp { cylindrical | spherical | toroidal }: orientation, dist_exp, major_radius, on the
// axis and off it.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("cylindrical", function { pattern { gradient x warp { cylindrical } } })
Show("cylindrical_y", function { pattern { gradient y warp { cylindrical } } })
Show("cylindrical_or", function { pattern { bozo warp { cylindrical orientation <1, 1, 0> dist_exp 1 } } })
Show("cylindrical_de", function { pattern { gradient <1, 0.5, 0.2> warp { cylindrical dist_exp 0.5 } } })
Show("cylindrical_de2", function { pattern { gradient <0.2, 0.5, 1> warp { cylindrical dist_exp 2 orientation y } } })
Show("spherical", function { pattern { gradient x warp { spherical } } })
Show("spherical_y", function { pattern { gradient y warp { spherical } } })
Show("spherical_or", function { pattern { bozo warp { spherical orientation <1, 1, 0> dist_exp 1 } } })
Show("spherical_de", function { pattern { gradient <1, 0.5, 0.2> warp { spherical dist_exp 0.5 } } })
Show("spherical_de2", function { pattern { gradient <0.2, 0.5, 1> warp { spherical dist_exp 2 orientation y } } })
Show("toroidal", function { pattern { gradient x warp { toroidal } } })
Show("toroidal_y", function { pattern { gradient y warp { toroidal } } })
Show("toroidal_or", function { pattern { bozo warp { toroidal orientation <1, 1, 0> dist_exp 1 } } })
Show("toroidal_de", function { pattern { gradient <1, 0.5, 0.2> warp { toroidal dist_exp 0.5 } } })
Show("toroidal_de2", function { pattern { gradient <0.2, 0.5, 1> warp { toroidal dist_exp 2 orientation y } } })
Show("toroidal_r", function { pattern { gradient <1, 1, 0> warp { toroidal major_radius 2 dist_exp 1 orientation x } } })
Show("toroidal_r05", function { pattern { gradient z warp { toroidal major_radius 0.5 } } })
