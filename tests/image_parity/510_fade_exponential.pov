// fade_power 1001: the exponential fade (Beer's law) of light inside a clear box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
box { <-1.5, 0.01, -0.5>, <1.5, 1.2, 0.5>
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 }
  interior { fade_distance 1.5 fade_power 1001 fade_color <0.2, 0.6, 1> }
}
