// POV-Ray 3.7's compatibility mode: a #version 3.6 scene that sets no assumed_gamma gets no
// gamma handling, so its colours and its shading reach the image as computed.
#version 3.6;
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
background { rgb <0.3, 0.2, 0.1> }
plane { y, 0 pigment { checker rgb <0.8, 0.7, 0.2> rgb <0.1, 0.3, 0.6> } }
sphere { <0, 1, 0>, 1
  pigment { gradient y color_map { [0 rgb <0.9, 0.2, 0.1>] [1 rgb <0.1, 0.5, 0.9>] } }
  finish { phong 0.6 }
}
