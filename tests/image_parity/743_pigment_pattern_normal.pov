// pigment_pattern in a normal: the generic tilt of the pigment's greyscale (a checker of
// gradients), alone, with a slope_map, and as a normal_map's pattern.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0.3, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare P = pigment { checker pigment { gradient x } pigment { gradient z } }
plane { y, 0 pigment { rgb 0.8 }
  normal { pigment_pattern { P } 1 scale 0.5 } finish { phong 0.8 } }
sphere { <-1.2, 1, 0.5>, 0.9 pigment { rgb <1, 0.6, 0.3> }
  normal { pigment_pattern { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.2 } 0.8
           slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } }
  finish { phong 0.8 } }
sphere { <1.2, 1, 0.5>, 0.9 pigment { rgb <0.3, 0.6, 1> }
  normal { pigment_pattern { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 0.5 }
           normal_map { [0.3 bumps 1 scale 0.1] [0.7 ripples 1 scale 0.2] } }
  finish { phong 0.8 } }
