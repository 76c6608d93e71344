// A linear sphere_sweep: spheres of changing radius joined by the cones tangent to both, one
// joint where a small sphere sits inside its neighbour's hull, cut by a box (its inside test).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.8 rgb <0.2, 0.3, 0.4> } }
sphere_sweep { linear_spline 5, <-2.5, 0, 0>, 0.3, <-1, 1.5, 0>, 0.5, <0, 0.2, -0.5>, 0.15,
  <1, 1.2, 0.5>, 0.6, <2.5, 0, 0>, 0.2
  pigment { rgb <1, 0.7, 0.4> } finish { phong 0.6 } }
difference {
  sphere_sweep { linear_spline 2, <-2, -0.5, 1.5>, 0.6, <2, -0.5, 1.5>, 0.3 }
  box { <-1, -0.5, 0>, <1, 1, 1.5> }
  pigment { rgb <0.5, 0.9, 0.6> }
}
