// height_field { function W, H { F } }: F run at every grid point as POV-Ray's parser does
// (x = i / (W - 1), y = j / (H - 1), image row j at z = 1 - y), 16-bit heights; and a PGM.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.4, -2.6> look_at <0, 0, 0.2> angle 50 }
light_source { <-3, 6, -4> color rgb 1 }
background { rgb <0.1, 0.1, 0.3> }
height_field { function 40, 30 { 0.5 + 0.3 * sin(x * 9) * cos(y * 7) + 0.2 * y }
  pigment { rgb <0.8, 0.7, 0.5> }
  translate <-1.05, 0, -0.5>
}
height_field { pgm "hf_grey.pgm" smooth
  pigment { rgb <0.5, 0.8, 0.6> }
  translate <0.05, 0, -0.5>
  scale <1, 0.6, 1>
}
