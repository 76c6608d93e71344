// Bilinear interpolation (interpolate 2) of a 4x4 image magnified across the view, repeated
// beyond it: the mix between texel centres and across the wrapped edges.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.5, -1.6> look_at <0.5, 0.5, 0> }
plane { z, 0
  pigment { image_map { png "c4.png" interpolate 2 } }
  finish { ambient 1 diffuse 0 }
}
