// Warped pigments: a repeat with flip and a black hole on the floor, a cylindrical warp on the
// sphere, a turbulence warp with transforms between warps on the wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0
  pigment { gradient x color_map { [0 rgb <0.9, 0.8, 0.2>] [0.5 rgb <0.2, 0.3, 0.8>] [1 rgb <0.9, 0.8, 0.2>] }
            warp { repeat x * 0.8 flip x } warp { black_hole <0.5, 0, 1>, 1.2 strength 1.5 } }
}
plane { z, 3
  pigment { checker rgb <0.8, 0.2, 0.2>, rgb 1 scale 0.4 warp { turbulence 0.4 octaves 3 } rotate 30 * z
            warp { toroidal major_radius 2 } }
}
sphere { <0, 1, 0>, 1
  pigment { gradient y color_map { [0 rgb 0] [0.5 rgb <0.2, 0.8, 0.3>] [1 rgb 1] } frequency 4
            warp { cylindrical orientation y dist_exp 1 } translate 0.1 }
  finish { phong 0.5 }
}
