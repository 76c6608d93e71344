// A poly keeps its bounded_by (POV-Ray never drops a poly's bounds): the unbounded quartic
// (a torus written as a quartic, its far half beyond the bound) is seen only by rays that
// meet the bounding sphere; clipped_by { bounded_by } shares the sphere as the clip too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.3, 0> }
light_source { <3, 8, -6> color rgb 1 }
plane { y, -1 pigment { rgb <0.6, 0.6, 0.5> } }
quartic { < 1, 0, 0, 0, 2, 0, 0, 2, 0, -2.18, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 2, 0, 1.82, 0, 0, 0, 0, 1, 0, -2.18, 0, 0.8281 >
  sturm
  bounded_by { sphere { <0.5, 0, 0>, 1.1 } }
  pigment { rgb <1, 0.6, 0.2> }
  translate <-1.6, 0, 0>
}
quartic { < 1, 0, 0, 0, 2, 0, 0, 2, 0, -2.18, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
            1, 0, 0, 2, 0, 1.82, 0, 0, 0, 0, 1, 0, -2.18, 0, 0.8281 >
  sturm
  bounded_by { sphere { <0.5, 0, 0>, 1.1 } }
  clipped_by { bounded_by }
  pigment { rgb <0.3, 0.7, 1> }
  translate <1.6, 0, 0>
}
