// Normalized-distance interpolation (interpolate 4) of the 4x4 image, repeated (left), and
// bicubic (interpolate 3) shown once (right).
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.2, 0.2, 0.2> }
camera { orthographic location <1.05, 0.5, -2> right 2.3 * x up 1.15 * y }
box { <-0.2, -0.2, 0>, <1, 1.2, 0.1>
  pigment { image_map { png "c4.png" interpolate 4 } }
  finish { ambient 1 diffuse 0 }
}
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { image_map { png "c4.png" interpolate 3 once } }
  finish { ambient 1 diffuse 0 }
  translate x * 1.1
}
