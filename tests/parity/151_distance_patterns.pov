// boxed, planar, spherical, cylindrical and onion: the distance patterns at points inside and
// outside their unit shapes, scaled, moved, with turbulence, frequency/phase and waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("boxed", function { pattern { boxed } })
Show("boxed_scale", function { pattern { boxed scale 6 } })
Show("boxed_moved", function { pattern { boxed scale <3, 5, 7> translate <1, -1, 0.5> } })
Show("planar", function { pattern { planar } })
Show("planar_scale", function { pattern { planar scale 4 rotate 30 * x } })
Show("spherical", function { pattern { spherical } })
Show("spherical_scale", function { pattern { spherical scale 7 frequency 3 phase 0.2 } })
Show("cylindrical", function { pattern { cylindrical } })
Show("cylindrical_scale", function { pattern { cylindrical scale 5 turbulence 0.3 } })
Show("onion", function { pattern { onion } })
Show("onion_scale", function { pattern { onion scale 0.37 translate <0.2, 0, 0> } })
Show("onion_turb", function { pattern { onion turbulence <0.3, 0.5, 0.1> octaves 3 sine_wave } })
ShowPigment("boxed_pigment", pigment { boxed scale 5 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("onion_pigment", pigment { onion color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
