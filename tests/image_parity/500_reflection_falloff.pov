// reflection { min, max falloff F }: a sphere reflecting a checker floor, little when facing
// the viewer, much at grazing angles.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.2, 0.1> rgb <0.1, 0.3, 0.9> } }
sphere { <0, 1, 0>, 1
  pigment { rgb <0.2, 0.2, 0.2> }
  finish { reflection { 0.05, 0.9 falloff 2 } }
}
