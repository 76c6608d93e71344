// tiling 2 as a normal: the tiles' value tilts the surface through the generic gradient.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0
  pigment { rgb <0.8, 0.7, 0.5> }
  normal { tiling 2 0.8 scale 0.6 }
  finish { ambient 0.1 diffuse 0.8 specular 0.4 roughness 0.02 }
}
