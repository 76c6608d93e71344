// pigment_pattern: the greyscale of a pigment (here a pigment_map of two patterns) used as the
// value of another pigment's colour map, on a plane and a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.6, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Mask = pigment { gradient x pigment_map { [0 checker rgb 0 rgb 1 scale 0.5] [1 bozo scale 0.3] } scale 3 }
plane { y, 0
  pigment { pigment_pattern { Mask } color_map { [0.2 rgb <0.1, 0.2, 0.5>] [0.8 rgb <0.9, 0.8, 0.6>] } }
}
sphere { <0, 1, 0>, 1
  pigment { pigment_pattern { onion color_map { [0 rgb 0] [1 rgb 1] } scale 0.3 } turbulence 0.2
            color_map { [0 rgb <1, 0, 0>] [1 rgb <1, 1, 0>] } }
}
