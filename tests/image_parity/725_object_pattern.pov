// The object pattern on a plane and a sphere: inside a CSG object (a cylinder with a box cut
// out, turned) one colour, outside the other; on the sphere two pigments, one a pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Shape = difference { cylinder { -y, y, 1.2 } box { <-0.4, -2, -2>, <0.4, 2, 2> } rotate 30 * y }
plane { y, 0 pigment { object { Shape rgb <0.2, 0.3, 0.6>, rgb <0.9, 0.7, 0.3> } } }
sphere { <1.5, 0.6, 0.5>, 0.6
  pigment { object { sphere { <1.5, 1.2, 0.5>, 0.5 }
                     pigment { checker rgb 1, rgb <0.8, 0.1, 0.1> scale 0.15 },
                     pigment { rgb <0.1, 0.7, 0.2> } } }
  finish { phong 0.4 } }
