// caustics: the fake caustics of a glass sphere's shadow on the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -4> look_at <0, 0.5, 0> }
light_source { <0, 6, -1> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <0, 1.1, 0>, 1
  pigment { rgbf <0.9, 0.95, 1, 0.9> }
  finish { ambient 0 diffuse 0.1 }
  interior { ior 1.5 caustics 0.15 }
}
