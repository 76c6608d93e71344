// A torus image_map (map_type 5) on a torus of major radius 1: u round the y axis, v round
// the tube.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -3> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
torus { 1, 0.35
  pigment { image_map { png "world.png" map_type 5 } }
  finish { ambient 0.3 diffuse 0.7 }
}
