// An 8-bit PNG decoded as POV-Ray 3.7 does: sRGB by default (left), `gamma 2.2` (middle), and
// a PNG with its own gAMA chunk (right).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1.5, 0.5, -2> right 3.2 * x up 1.2 * y }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "c4.png" } } finish { F } }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "c4.png" gamma 2.2 } } finish { F } translate x * 1.05 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { "c4_gama.png" } } finish { F } translate x * 2.1 }
