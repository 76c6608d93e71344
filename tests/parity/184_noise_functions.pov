// f_noise3d and f_snoise3d under the default and each global_settings noise_generator
// (a function reads the setting in force when it is called), and f_noise_generator per
// generator number, at the shared points.
// Values at the 72 points of pattern_points.inc.
#version 3.7;
#include "pattern_points.inc"
Show("f_noise3d", function { f_noise3d(x, y, z) })
Show("f_snoise3d", function { f_snoise3d(x, y, z) })
Show("noise_generator_0", function { f_noise_generator(x, y, z, 0) })
Show("noise_generator_0_scaled", function { f_noise_generator(x * 3.7, y * 0.3, z - 11, 0) })
Show("noise_generator_1", function { f_noise_generator(x, y, z, 1) })
Show("noise_generator_1_scaled", function { f_noise_generator(x * 3.7, y * 0.3, z - 11, 1) })
Show("noise_generator_2", function { f_noise_generator(x, y, z, 2) })
Show("noise_generator_2_scaled", function { f_noise_generator(x * 3.7, y * 0.3, z - 11, 2) })
Show("noise_generator_3", function { f_noise_generator(x, y, z, 3) })
Show("noise_generator_3_scaled", function { f_noise_generator(x * 3.7, y * 0.3, z - 11, 3) })
global_settings { noise_generator 1 }
Show("f_noise3d_ng1", function { f_noise3d(x, y, z) })
Show("f_snoise3d_ng1", function { f_snoise3d(x, y, z) })
global_settings { noise_generator 2 }
Show("f_noise3d_ng2", function { f_noise3d(x, y, z) })
Show("f_snoise3d_ng2", function { f_snoise3d(x, y, z) })
global_settings { noise_generator 3 }
Show("f_noise3d_ng3", function { f_noise3d(x, y, z) })
Show("f_snoise3d_ng3", function { f_snoise3d(x, y, z) })
