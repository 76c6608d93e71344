// A spherical image_map (map_type 1) on a sphere, bilinear: longitude across the 8x4 image,
// latitude up it, lit.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -3.2> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
sphere { 0, 1
  pigment { image_map { png "world.png" map_type 1 interpolate 2 } rotate y * 30 }
  finish { ambient 0.2 diffuse 0.8 }
}
