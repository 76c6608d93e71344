// The same texels from four formats: PPM (linear by POV-Ray's rule), TGA (sRGB), a 16-bit
// PNG (sRGB) and a PGM (grey, linear).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <2.1, 0.5, -2> right 4.4 * x up 1.1 * y }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { ppm "c4.ppm" } } finish { F } }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { tga "c4.tga" } } finish { F } translate x * 1.05 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { png "c4_16.png" } } finish { F } translate x * 2.1 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { pgm "grey4.pgm" } } finish { F } translate x * 3.15 }
