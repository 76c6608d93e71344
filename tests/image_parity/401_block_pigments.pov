// Block patterns of pigments: checker, hexagon and brick whose entries are patterned pigments,
// each drawn per entry.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Stripes = pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [1 rgb <1, 1, 0.3>] } scale 0.25 }
#declare Rings = pigment { onion color_map { [0 rgb <0, 0.2, 0.8>] [1 rgb 1] } scale 0.2 }
plane { y, 0 pigment { checker pigment { Stripes } pigment { Rings } scale 0.8 } }
sphere { <-1, 1, 0>, 0.8
  pigment { hexagon pigment { Stripes } pigment { Rings } pigment { rgb <0.2, 0.7, 0.3> }
            rotate -90 * x scale 0.3 }
}
sphere { <1, 1, 0>, 0.8
  pigment { brick pigment { rgb 0.8 } pigment { Stripes } scale 0.1 }
}
