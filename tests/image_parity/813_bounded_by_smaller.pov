// bounded_by smaller than the object: POV-Ray drops a sphere's bounding object as unnecessary
// but keeps its box, so rays that miss the box miss the sphere (it is cut at the box's
// outline, not at the box); a union keeps its bounding sphere, which cuts at its silhouette.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> }
light_source { <-3, 6, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
sphere { <-1.5, 1, 0>, 1
  bounded_by { box { <-2.2, 0.3, -1>, <-0.8, 2, 1> } }
  pigment { rgb <1, 0.4, 0.3> }
}
union {
  box { <0.6, 0, -0.5>, <2.4, 1.8, 0.5> }
  cylinder { <1.5, 0, 0>, <1.5, 2.2, 0>, 0.3 }
  bounded_by { sphere { <1.5, 1, -0.5>, 0.9 } }
  pigment { rgb <0.3, 0.6, 1> }
}
