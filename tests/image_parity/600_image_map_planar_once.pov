// A planar image_map shown once on a plane facing the camera: the unit square holds the
// 4x4 image (row 0 at the top), the rest of the plane is clear and shows the background.
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <0.1, 0.2, 0.3> }
camera { location <0.5, 0.5, -2.2> look_at <0.5, 0.5, 0> }
light_source { <-2, 3, -5> color rgb 1 }
plane { z, 0
  pigment { image_map { png "c4.png" once } translate <-0.1, 0.05, 0> }
  finish { ambient 0.3 diffuse 0.7 }
}
