// bump_map: a grey image's values as heights tilt the normal of a box face (planar map,
// bilinear interpolation, bump_size), lit from the side so the slopes show.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> right 1.33 * x up y }
light_source { <-3, 2, -2> color rgb 1 }
box { <0, 0, 0>, <1, 1, 0.1>
  pigment { rgb <0.9, 0.8, 0.6> }
  normal { bump_map { png "bump16.png" interpolate 2 bump_size 3 } }
  finish { ambient 0.1 diffuse 0.9 } }
