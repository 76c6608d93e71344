// conserve_energy: a glass sphere transmits what its Fresnel reflection does not take.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.8, 0.1, 0.1> } }
sphere { <0, 1, 0>, 1
  pigment { rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel } conserve_energy }
  interior { ior 1.5 }
}
