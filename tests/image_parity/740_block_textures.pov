// Block patterns of textures: square (four), triangular and cubic (six) textures, each entry
// drawn whole; the cubic one leaves its last two textures out (the #default texture).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare A = texture { pigment { rgb <1, 0.2, 0.1> } finish { ambient 0.3 } }
#declare B = texture { pigment { gradient x color_map { [0 rgb 0] [1 rgb <0, 1, 0>] } } }
#declare C = texture { pigment { rgb <0.1, 0.3, 1> } finish { phong 0.8 } }
#declare D = texture { pigment { checker rgb 1 rgb 0.5 scale 0.1 } }
plane { y, 0 texture { square texture { A } texture { B } texture { C } texture { D } scale 0.7 } }
box { <-2.5, 0, 0>, <-1.2, 1.3, 1.3>
  texture { triangular texture { A } texture { B } texture { C } texture { D }
            texture { A scale 0.5 } texture { pigment { rgb <1, 1, 0> } } scale 0.3 rotate x*90 } }
sphere { <1.2, 0.8, 0.5>, 0.8
  texture { cubic texture { A } texture { B } texture { C } texture { D } } }
