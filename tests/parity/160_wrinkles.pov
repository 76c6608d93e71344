// wrinkles: ten octaves of noise, per noise_generator, scaled, turbulence and waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("wrinkles", function { pattern { wrinkles } })
Show("wrinkles_ng1", function { pattern { wrinkles noise_generator 1 } })
Show("wrinkles_ng2", function { pattern { wrinkles noise_generator 2 } })
Show("wrinkles_ng3", function { pattern { wrinkles noise_generator 3 } })
Show("wrinkles_scale", function { pattern { wrinkles scale 0.25 noise_generator 1 } })
Show("wrinkles_turb", function { pattern { wrinkles turbulence 0.3 noise_generator 3 } })
Show("wrinkles_cubic", function { pattern { wrinkles cubic_wave frequency 2 } })
ShowPigment("wrinkles_pigment", pigment { wrinkles color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
