// fade_distance, fade_power 2, fade_color: light inside a glass sphere fades with distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } }
sphere { <0, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 0.8 fade_power 2 fade_color <1, 0.3, 0.2> }
}
