// uv_mapping with the pigment's own transform: scale 0.5 in (u, v) repeats the image twice
// each way round the sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -3.5> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
sphere { 0, 1
  pigment { uv_mapping image_map { png "world.png" } scale 0.5 }
  finish { ambient 0.3 diffuse 0.7 }
  rotate y * -20
}
