// mandel with its default colour map on a wall, julia with a map and an interior type on a
// sphere, magnet on the floor: the fractals in the x-y plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { z, 2 pigment { mandel 60 scale 1.2 translate <0.6, 1.2, 0> } finish { ambient 0.3 } }
plane { y, 0 pigment { magnet 1 mandel 40 color_map { [0 rgb <0.1, 0.1, 0.3>] [1 rgb <1, 0.8, 0.2>] } rotate x * 90 scale 2 } }
sphere { <0, 1, 0>, 1
  pigment { julia <-0.7, 0.27>, 50 interior 1, 1 exponent 2
            color_map { [0 rgb <0, 0, 0.2>] [0.3 rgb <0.9, 0.5, 0.1>] [1 rgb 1] } scale 0.8 }
  finish { phong 0.5 }
}
