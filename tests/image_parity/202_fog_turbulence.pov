// Fog with turbulence: each ray's depth is shortened by up to turb_depth times POV-Ray's
// turbulence at the ray's middle (scaled by the turbulence vector), less so the longer the
// ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.1, 0.1, 0.3> }
fog {
  distance 6 color rgb <0.8, 0.8, 0.85>
  turbulence <0.6, 0.5, 0.7> turb_depth 0.8 octaves 5 omega 0.6 lambda 2.2
}
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.9> rgb <0.1, 0.2, 0.1> } }
sphere { <0, 1, 1>, 1 pigment { rgb <1, 0.3, 0.1> } }
box { <-5, 0, 4>, <5, 4, 5> pigment { rgb <0.3, 0.5, 0.9> } }
