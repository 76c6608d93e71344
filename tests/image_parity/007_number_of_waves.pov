// global_settings' number_of_waves: ripples and waves sum that many wave sources while
// rendering (here 3, not the default 10), in pigments and in normals alike.
#version 3.7;
global_settings { assumed_gamma 1.0 number_of_waves 3 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, -1
  pigment { ripples frequency 2 color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <0.9, 0.9, 0.7>] } }
}
sphere { <-1.1, 0.2, 0>, 1
  pigment { waves frequency 3 color_map { [0 rgb <0.6, 0.1, 0.1>] [1 rgb <0.9, 0.8, 0.2>] } }
}
sphere { <1.1, 0.2, 0>, 1
  pigment { rgb <0.7, 0.7, 0.8> }
  normal { waves 0.8 frequency 4 }
  finish { phong 0.6 }
}
