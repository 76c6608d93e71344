// reflection { C metallic }: the reflection tinted by the surface colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1
  pigment { rgb <1, 0.6, 0.1> }
  finish { diffuse 0.2 reflection { 0.8 metallic } }
}
