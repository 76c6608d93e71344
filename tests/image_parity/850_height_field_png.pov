// height_field from an 8-bit grey PNG: POV-Ray's two triangles a cell, flat normals, the
// heights the grey values times 257 (of 65536), the image's bottom row at z = 0.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 1.6, -1.4> look_at <0.5, 0.2, 0.5> angle 50 }
light_source { <-3, 5, -4> color rgb 1 }
background { rgb <0.1, 0.1, 0.3> }
height_field { png "hf_grey8.png"
  pigment { gradient y color_map { [0 rgb <0.2, 0.6, 0.2>] [1 rgb <1, 1, 1>] } }
  scale <1, 0.4, 1>
}
