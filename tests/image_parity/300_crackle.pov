// crackle on a plane and a sphere: the Voronoi cells through a colour map, one with a form and
// metric of its own, the other solid (one flat colour per cell).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0
  pigment { crackle solid color_map { [0 rgb <0.9, 0.3, 0.1>] [0.5 rgb <0.2, 0.6, 0.3>] [1 rgb <0.1, 0.2, 0.9>] }
            scale 0.6 }
}
sphere { <0, 1, 0>, 1
  pigment { crackle form <1, -0.3, 0.2> metric 1.5
            color_map { [0 rgb 0] [0.08 rgb <1, 0.9, 0.6>] [0.5 rgb <0.6, 0.3, 0.1>] } scale 0.4 }
  finish { phong 0.5 }
}
