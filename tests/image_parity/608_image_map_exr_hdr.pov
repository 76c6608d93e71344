// Float images are linear light: an OpenEXR and a Radiance HDR file of the same texels, each
// bilinear, on two boxes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1, 0.5, -2> right 2.2 * x up 1.1 * y }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { exr "c4.exr" interpolate 2 } } finish { F } }
box { <0, 0, 0>, <1, 1, 0.1> pigment { image_map { "c4.hdr" interpolate 2 } } finish { F } translate x * 1.05 }
