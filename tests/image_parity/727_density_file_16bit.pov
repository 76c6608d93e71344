// density_file df3 of 16-bit voxels (the same waves) on a sphere, tricubic, scaled and moved
// so the unit cube of the file covers part of it; outside the cube the value is 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -3> look_at 0 }
light_source { <-3, 3, -4> color rgb 1 }
sphere { 0, 1
  pigment { density_file df3 "wave16.df3" interpolate 2 translate -0.5 scale 1.6 rotate <20, 30, 0>
            color_map { [0 rgb <0.1, 0.1, 0.2>] [1 rgb <0.2, 1, 0.6>] } }
  finish { ambient 0.2 diffuse 0.8 } }
