// average: pigment_map and texture_map entries averaged with their weights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0.6, 0> }
light_source { <-3, 6, -4> color rgb 1 }
#declare Stripes = pigment { gradient x color_map { [0 rgb <1, 0.2, 0>] [1 rgb <1, 1, 0.3>] } scale 0.5 }
#declare Rings = pigment { onion color_map { [0 rgb <0, 0.2, 0.8>] [1 rgb 1] } scale 0.3 }
plane { y, 0 pigment { average pigment_map { [1 Stripes] [2 Rings] [0.5 rgb 0] } } }
sphere { <0, 1, 0>, 1
  texture { average texture_map { [1 pigment { Stripes } finish { phong 0.8 }]
                                  [3 pigment { Rings } finish { ambient 0.3 }] } }
}
