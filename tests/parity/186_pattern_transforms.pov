// The transforms of a pattern and of a pigment, which the point goes through first: scale
// (negative too), rotate (beyond a turn), translate, matrix, declared transforms, their inverse
// and a transform inside a transform, several in a row, and around warps. POV-Ray keeps each
// transform's inverse beside its matrix, composed step by step; the far points show its last
// bits.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
#declare T = transform { rotate <10, 20, 30> scale <0.5, 2, 1.5> translate <1, 2, 3> }
#declare U = transform { T scale 0.7 rotate -40 * y }
Show("scale", function { pattern { gradient <1, 0.3, 0.2> scale 0.37 } })
Show("scale_neg", function { pattern { gradient <1, 1, 0> scale <-0.3, 2, -1.5> } })
Show("rotate", function { pattern { gradient <1, 0.3, 0.2> rotate <33, -47, 12> } })
Show("rotate_big", function { pattern { bozo rotate <400, -725, 12.5> } })
Show("translate", function { pattern { onion translate <1000, -2, 5.5> } })
Show("several", function { pattern { gradient <1, 1, 0> scale <-0.3, 2, -1.5> rotate <33, -47, 12> translate <1000, -2, 5> } })
Show("many", function { pattern { wood turbulence 0.1 scale 0.3 rotate 10 * x scale 2 rotate 20 * y translate 0.5 rotate 30 * z } })
Show("matrix", function { pattern { gradient <1, 0.3, 0.2> matrix <1, 0.2, 0, 0.1, 1.5, 0.3, 0, -0.2, 0.8, 1, 2, 3> } })
Show("matrix_bozo", function { pattern { bozo matrix <0.7, 0.2, 0.1, -0.3, 1.1, 0, 0.2, 0.1, 0.9, 0.5, 0, -1> scale 2 } })
Show("transform", function { pattern { onion transform T } })
Show("transform_inverse", function { pattern { onion transform { T inverse } } })
Show("transform_nested", function { pattern { gradient <1, 2, 3> transform U } })
Show("transform_nested_inverse", function { pattern { gradient <1, 2, 3> transform { U inverse } translate x } })
Show("transform_warp", function { pattern { gradient x transform T warp { repeat x * 0.7 } transform { T inverse } } })
ShowPigment("pigment_scale_rotate", pigment { marble turbulence 0.5 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } scale <0.3, 0.5, 0.7> rotate <10, 70, -20> })
ShowPigment("pigment_matrix", pigment { gradient x color_map { [0 rgb 0] [1 rgb 1] } matrix <1, 0.2, 0, 0.1, 1.5, 0.3, 0, -0.2, 0.8, 1, 2, 3> })
ShowPigment("pigment_transform", pigment { onion color_map { [0 rgb 0] [1 rgb 1] } transform U })
ShowPigment("pigment_transform_inverse", pigment { leopard color_map { [0 rgb 0] [1 rgb 1] } transform { U inverse } })
