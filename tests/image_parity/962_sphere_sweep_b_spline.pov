// A b_spline sphere_sweep: the sphere follows the uniform cubic B-spline of its control
// spheres (POV-Ray's matrix), the radius too; it starts and ends near the second and
// second-to-last control spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
sphere_sweep { b_spline 6, <-3, 0, 0>, 0.2, <-2, 1.5, 0>, 0.4, <-0.5, -0.5, 0>, 0.3,
  <0.5, 2, 0.5>, 0.5, <2, 0, 0>, 0.2, <3, 1.5, 0>, 0.4
  pigment { rgb <0.6, 0.7, 1> } finish { phong 0.6 } }
