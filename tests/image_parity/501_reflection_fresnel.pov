// reflection { min, max fresnel } with the interior's ior: the reflected amount follows the
// Fresnel term of glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker rgb <0.9, 0.9, 0.2> rgb <0.1, 0.5, 0.2> } }
sphere { <0, 1, 0>, 1
  pigment { rgb <0.1, 0.1, 0.3> }
  finish { reflection { 0, 1 fresnel } }
  interior { ior 1.5 }
}
