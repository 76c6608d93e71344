// normal { average normal_map { [W N] ... } }: the entries' tilted normals, weighted by W
// (1 when left out), as POV-Ray's ComputeAverage mixes them.
#version 3.7; global_settings { assumed_gamma 1.0 }
camera { location <0,0,-5> look_at 0 }
light_source { <3,5,-4> rgb 1 }
sphere { <-1.1,0,0>, 1 pigment { rgb <1,0.8,0.4> }
  normal { average normal_map { [gradient x, -5.0 scallop_wave scale 0.5]
                                [gradient y, -5.0 scallop_wave scale 0.5] } } }
sphere { <1.1,0,0>, 1 pigment { rgb <0.5,0.8,1> }
  normal { average normal_map { [3 bumps 1 scale 0.2] [1 ripples 2 frequency 3] }
           rotate z*20 } }
