// bump_map with `once`: the image covers one unit square of a plane scaled by 2; beyond it
// the plane keeps its own normal. use_color, the default, stated.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0, 0> }
light_source { <-3, 4, -1> color rgb 1 }
plane { y, 0
  pigment { rgb 0.8 }
  normal { bump_map { png "bump16.png" once use_color interpolate 2 bump_size 4 }
           rotate x * 90 scale 2 translate <-1, 0, -1> }
  finish { ambient 0.1 diffuse 0.9 } }
