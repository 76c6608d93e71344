// Ground fog (fog_type 2): dense below fog_offset, thinning above it as 1 / (1 + h^2) with
// h the height over the offset in units of fog_alt. Rays that miss reach the fog at
// POV-Ray's infinite distance, so the sky above stays clear.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -8> look_at <0, 1, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.2, 0.4, 0.8> }
fog { fog_type 2 distance 3 color rgb <0.9, 0.9, 0.9> fog_offset 0.5 fog_alt 0.6 }
plane { y, 0 pigment { checker rgb <0.8, 0.6, 0.3> rgb <0.3, 0.2, 0.1> } }
sphere { <0, 1, 2>, 1 pigment { rgb <0.9, 0.1, 0.1> } }
box { <-4, 0, 6>, <-2, 3, 7> pigment { rgb <0.2, 0.2, 0.9> } }
