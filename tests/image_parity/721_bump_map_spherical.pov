// bump_map on a sphere: map_type 1 (spherical), no interpolation (each texel a facet), the
// amount after the block (`bump_map { } 2`), a scaled normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3.2> look_at 0 }
light_source { <-4, 3, -3> color rgb 1 }
sphere { 0, 1
  pigment { rgb <0.6, 0.8, 0.9> }
  normal { bump_map { png "bump16.png" map_type 1 } 2 }
  finish { ambient 0.1 diffuse 0.9 specular 0.3 } }
