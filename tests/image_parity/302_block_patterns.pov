// square, triangular and cubic with their colour lists (and cubic with POV-Ray's default
// colours) on a floor, a wall and a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { square rgb <0.9, 0.9, 0.8>, rgb <0.3, 0.3, 0.3>, rgb <0.7, 0.2, 0.2>, rgb <0.2, 0.5, 0.7> scale 0.7 } }
plane { z, 3 pigment { triangular rgb 1, rgb <1, 0, 0>, rgb <0, 1, 0>, rgb <0, 0, 1>, rgb <1, 1, 0>, rgb <0, 1, 1> rotate x * 90 scale 0.5 } }
sphere { <0, 1, 0>, 1 pigment { cubic rotate <20, 30, 0> } finish { phong 0.5 } }
