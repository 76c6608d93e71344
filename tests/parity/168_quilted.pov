// quilted: control0 and control1 (single precision) including 0, 1, negative and large,
// scaled, turbulence, waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("quilted", function { pattern { quilted } })
Show("quilted_00", function { pattern { quilted control0 0 control1 0 } })
Show("quilted_01", function { pattern { quilted control0 0 control1 1 } })
Show("quilted_10", function { pattern { quilted control0 1 control1 0 } })
Show("quilted_mid", function { pattern { quilted control0 0.33 control1 0.77 } })
Show("quilted_neg", function { pattern { quilted control0 -0.5 control1 1.5 } })
Show("quilted_big", function { pattern { quilted control0 3 control1 -2 } })
Show("quilted_scale", function { pattern { quilted scale 0.3 rotate 20 * z } })
Show("quilted_turb", function { pattern { quilted turbulence 0.2 sine_wave } })
ShowPigment("quilted_pigment", pigment { quilted control0 0.2 control1 0.9 color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
