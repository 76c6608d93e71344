// image_pattern: a grey image's values (read as they are, no gamma) pick colours from a colour
// map (left); use_alpha reads the alpha of an RGBA image (right).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1, 0.5, -2> right 2.2 * x up 1.1 * y }
#declare F = finish { ambient 1 diffuse 0 }
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_pattern { png "grey4.png" interpolate 2 }
            color_map { [0 rgb <0, 0, 0.5>] [0.5 rgb <1, 0.5, 0>] [1 rgb <1, 1, 1>] } }
  finish { F } }
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_pattern { png "c4_rgba.png" use_alpha }
            color_map { [0 rgb <0, 0.4, 0>] [1 rgb <1, 0.9, 0.8>] } }
  finish { F } translate x * 1.05 }
