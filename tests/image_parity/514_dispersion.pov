// dispersion with dispersion_samples: a glass sphere splits a striped floor into colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { gradient x color_map { [0.5 rgb 1] [0.5 rgb 0.05] } scale 0.4 } }
sphere { <0, 1, 0>, 1
  pigment { rgbf 1 }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.5 dispersion 1.15 dispersion_samples 7 }
}
