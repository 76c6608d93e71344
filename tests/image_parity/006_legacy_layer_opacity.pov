// A scene of #version 3.6 (with assumed_gamma, so gamma is handled): POV-Ray 3.7 scales a
// texture layer's own light by 3.6's opacity, 1 - (filter * max(r, g, b) + transmit), so a
// filtering layer over another is darker than in a 3.7 scene.
#version 3.6;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.3, 0> }
light_source { <-4, 6, -5> color rgb 1.5 }
plane { y, -1 pigment { checker rgb 0.2 rgb 0.8 } }
sphere { <-1.1, 0, 0>, 1
  texture { pigment { rgb <0.8, 0.5, 0.3> } finish { specular 0.35 roughness 0.005 } }
  texture { pigment { granite color_map { [0 rgbf <0.9, 0.6, 0.2, 0.8>] [0.5 rgbt <0.3, 0.2, 0.1, 0.4>] [1 rgbf <0.6, 0.9, 0.3, 0.5>] } scale 0.8 } }
}
sphere { <1.1, 0, 0>, 1
  pigment { rgbf <0.2, 0.9, 0.4, 0.6> }
  finish { phong 0.5 }
}
