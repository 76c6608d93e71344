// Alpha as transmit, and filter all / transmit all: three thin boxes of image maps in front
// of a checkered wall, lit from the camera (their shadows fall behind them).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 0.55, -3> look_at <1.5, 0.55, 0> }
light_source { <1.5, 0.55, -3> color rgb 1 }
plane { z, 1 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.2, 0.5, 0.2> scale 0.27 translate <0.013, 0.021, 0> } }
#declare F = finish { ambient 0.4 diffuse 0.6 }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "c4_rgba.png" once } } finish { F }
      translate <-0.5, 0, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "c4.png" once filter all 0.6 } } finish { F }
      translate <1, 0, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "c4_rgba.png" once transmit all 0.3 } }
      finish { F } translate <2.5, 0, 0> }
