// A cylindrical image_map (map_type 2, once) round a cylinder of height 1: the image wraps
// round the y axis, and above and below it the cylinder is clear.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.3, 0.3, 0.35> }
camera { location <0, 1.2, -3.5> look_at <0, 0.5, 0> }
light_source { <-3, 4, -5> color rgb 1 }
cylinder { <0, -0.3, 0>, <0, 1.3, 0>, 1
  pigment { image_map { png "world.png" map_type 2 once } rotate y * -60 }
  finish { ambient 0.3 diffuse 0.7 }
}
