// emission: light the surface gives out whatever lights it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { rgb 0.5 } }
sphere { <-1.1, 1, 0>, 1 pigment { rgb <1, 0.5, 0.2> } finish { emission 0.6 } }
sphere { <1.1, 1, 0>, 1 pigment { rgb <0.2, 0.5, 1> } finish { ambient 0 emission <0.2, 0.8, 0.4> } }
