// tiling 12 (rectangles turning around squares) on a plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -5> look_at <0, 0, 0.5> angle 50 }
light_source { <-4, 9, -6> color rgb 1 }
plane { y, 0
  pigment { tiling 12 color_map { [0 rgb <1, 1, 0.9>] [0.33 rgb <0.9, 0.3, 0.1>] [0.34 rgb <0.2, 0.6, 0.9>] [0.66 rgb <0.1, 0.1, 0.5>] [0.67 rgb <0.3, 0.9, 0.3>] [1 rgb <0, 0.2, 0>] } scale 0.4 }
  finish { ambient 0.15 diffuse 0.85 }
}
