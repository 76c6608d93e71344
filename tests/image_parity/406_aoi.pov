// aoi: the angle between the surface normal and the ray picks the colour (1 head-on, 0.5
// grazing), on a sphere (its rim grazing) and on a plane (the angle growing with distance);
// through a pigment_map too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0
  pigment { aoi pigment_map { [0.55 checker rgb 0.2 rgb 0.8] [0.8 rgb <0.9, 0.9, 0.2>] } }
}
sphere { <0, 1, 0>, 1
  pigment { aoi color_map { [0.5 rgb <0, 0, 1>] [0.75 rgb <0, 1, 0>] [1 rgb <1, 0, 0>] } }
  finish { ambient 0.3 }
}
