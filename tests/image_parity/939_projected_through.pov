// projected_through: light only where the way to the light crosses the object, which is
// not itself in the scene.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 1, 0> }
#declare Hole = box { <-0.6, 0.6, -2.1>, <0.6, 1.8, -1.9> };
light_source { <0, 1.5, -5> color rgb 1.5 projected_through { Hole } }
light_source { <0, 5, -6> color rgb 0.2 shadowless }
plane { z, 2 pigment { rgb 0.8 } }
plane { y, 0 pigment { rgb 0.5 } }
sphere { <0.8, 1, 0>, 0.4 pigment { rgb <0.9, 0.3, 0.3> } }
