// height_field smooth from a 16-bit grey PNG: POV-Ray's vertex normals (16-bit storage) blended
// across each cell; rotated and scaled unevenly.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -2.2> look_at <0, 0.1, 0> angle 45 }
light_source { <3, 5, -2> color rgb 1 }
background { rgb <0.1, 0.1, 0.3> }
height_field { png "hf_grey16.png" smooth
  pigment { rgb <0.9, 0.6, 0.3> }
  finish { phong 0.6 }
  translate <-0.5, 0, -0.5>
  scale <2, 0.5, 1.6>
  rotate y * 25
}
