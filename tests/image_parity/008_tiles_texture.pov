// tiles { A... tile2 B... }: a checker of two layered textures, tile2 first (POV-Ray draws
// it as checker texture { B } texture { A }).
#version 3.7; global_settings { assumed_gamma 1.0 }
camera { location <0,3,-4> look_at 0 }
light_source { <2,5,-3> rgb 1 }
plane { y, 0 texture { tiles { texture { pigment { rgb <1,0,0> } } texture { pigment { bozo scale .2 color_map{[0 rgbt <0,0,0,1>][1 rgb 1]} } } tile2 texture { pigment { rgb <0,0,1> } finish { phong 1 } } } scale 0.7 rotate y*20 } }
sphere { <0,1,0>, 1 texture { tiles { texture { pigment { rgb <1,1,0> } } tile2 texture { pigment { rgb <0,1,0> } } } scale .3 } }
