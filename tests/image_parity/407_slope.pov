// slope: the surface normal's angle against a direction picks the colour (a sphere and a
// tilted box), with the `slope { <dir>, low, high }` range form and the short `slope y`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <-1, 1, 0>, 0.9
  pigment { slope y color_map { [0 rgb <0.2, 0.2, 0.9>] [0.5 rgb <0.2, 0.8, 0.2>] [1 rgb 1] } }
}
sphere { <1.1, 1, 0>, 0.9
  pigment { slope { <1, 1, 0>, 0.5, 1.0 } color_map { [0 rgb <0.5, 0.1, 0.1>] [1 rgb <1, 0.9, 0.2>] } }
  finish { phong 0.4 }
}
