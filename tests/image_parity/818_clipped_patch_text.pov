// clipped_by on a bicubic patch (nsc's NURBS, served through the clip) and on text.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.7, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, 0 pigment { rgb <0.6, 0.6, 0.7> } }
bicubic_patch { type 1 flatness 0 u_steps 4 v_steps 4
  <-2.5, 0.2, -1>, <-2, 1.5, -1>, <-1, 1.5, -1>, <-0.5, 0.2, -1>,
  <-2.5, 0.8, 0>, <-2, 2, 0>, <-1, 2, 0>, <-0.5, 0.8, 0>,
  <-2.5, 0.8, 1>, <-2, 2, 1>, <-1, 2, 1>, <-0.5, 0.8, 1>,
  <-2.5, 0.2, 2>, <-2, 1.5, 2>, <-1, 1.5, 2>, <-0.5, 0.2, 2>
  clipped_by { sphere { <-1.5, 1, -0.5>, 1.2 } }
  pigment { rgb <1, 0.7, 0.2> }
}
text { ttf "timrom.ttf" "Clip" 0.3, 0
  clipped_by { plane { <1, 1, 0>, 1.1 } }
  pigment { rgb <0.3, 0.6, 1> }
  scale 0.9 translate <0.2, 0.3, 0>
}
