// material_map with `once`, on a plane: one square of the image under a scaled texture; beyond
// it the first texture (entry 0), as POV-Ray draws a point off the image. Two textures, so
// the red code 2 is the last (POV-Ray takes only a code above the count modulo it).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -3> look_at <0, 0, 0.5> }
light_source { <-3, 5, -2> color rgb 1 }
plane { y, 0
  texture { material_map { ppm "mat4.ppm" once
      texture { pigment { rgb <0.9, 0.8, 0.2> } finish { ambient 0.2 diffuse 0.8 } }
      texture { pigment { rgb <0.2, 0.3, 0.8> } finish { ambient 0.2 diffuse 0.8 } } }
    rotate x * 90 scale 2 translate <-1, 0, -0.5> } }
