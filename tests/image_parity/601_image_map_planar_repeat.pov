// A planar image_map repeated over a floor seen in perspective (rotated onto the xz plane and
// scaled): every copy of the 8x4 image, with the texel edges where POV-Ray puts them.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, 0
  pigment { image_map { png "world.png" } rotate x * 90 scale 1.5 translate <0.3, 0, 0.2> }
}
