// tiling 27 (Penrose rhombi) on a plane, moved off the centre.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0
  pigment { tiling 27 color_map { [0 rgb <1, 1, 1>] [0.5 rgb <1, 0.5, 0>] [1 rgb <0.05, 0.1, 0.3>] } scale 1.2 translate <1, 0, 2> }
  finish { ambient 0.15 diffuse 0.85 }
}
