// A cubic_spline sphere_sweep: the Catmull-Rom spline through its control spheres (the first
// and last steer only), the radius too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
sphere_sweep { cubic_spline 6, <-3, 0, 0>, 0.2, <-2, 0, 0>, 0.3, <-0.5, 1.5, 0>, 0.4,
  <0.5, 0, -0.5>, 0.25, <2, 1, 0>, 0.4, <3, 0, 0>, 0.2
  pigment { rgb <1, 0.6, 0.6> } finish { phong 0.6 } }
