// crackle per offset and solid: offsets in each metric, solid (the noise at the nearest
// nucleus) per noise_generator, turbulence and waves.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("crackle_off05", function { pattern { crackle offset 0.5 } })
Show("crackle_off_m1", function { pattern { crackle offset 0.2 metric 1 form <0.5, 0.2, 0.1> } })
Show("crackle_off_m3", function { pattern { crackle offset 0.3 metric 3 } })
Show("crackle_off2", function { pattern { crackle offset 2 form <1, 0, 0> } })
Show("crackle_solid", function { pattern { crackle solid } })
Show("crackle_solid_ng1", function { pattern { crackle solid noise_generator 1 } })
Show("crackle_solid_ng3", function { pattern { crackle solid noise_generator 3 } })
Show("crackle_solid_m1", function { pattern { crackle solid metric 1 scale 0.5 } })
Show("crackle_turb", function { pattern { crackle turbulence 0.4 scale 0.5 } })
Show("crackle_sine", function { pattern { crackle frequency 3 sine_wave } })
ShowPigment("crackle_pigment", pigment { crackle color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
ShowPigment("crackle_solid_pigment", pigment { crackle solid color_map { [0 rgb <1, 0, 0>] [0.4 rgb <0, 1, 0.5>] [1 rgb <0, 0, 1>] } })
