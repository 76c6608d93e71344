// height_field from an 8-bit RGB PNG (red the high byte, green the low one, as POV-Ray
// reads colour images) cut at water_level 0.4, over a plane that shows its shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 1.4, -1.3> look_at <0.5, 0.1, 0.5> angle 55 }
light_source { <-2, 4, -3> color rgb 1 }
plane { y, -0.05 pigment { rgb 0.7 } }
height_field { png "hf_rgb8.png" water_level 0.4
  pigment { rgb <0.4, 0.5, 0.9> }
  scale <1, 0.5, 1>
}
