// A transparent isosurface with all_intersections (every crossing found, so the refracted
// and shadow rays see both walls), and one with max_trace 2 in a CSG difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <-3, 6, -4> color rgb 1 }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.3 } }
isosurface {
  function { x*x + y*y + z*z - 0.8 }
  max_gradient 3.5
  all_intersections
  pigment { rgbf <1, 0.9, 0.8, 0.7> } finish { phong 0.6 }
  interior { ior 1.3 }
  translate <-1.2, 0, 0>
}
difference {
  box { -0.8, 0.8 }
  isosurface {
    function { x*x + y*y + z*z - 1 }
    max_gradient 2.5
    max_trace 2
    contained_by { box { -1.2, 1.2 } }
  }
  pigment { rgb <0.9, 0.4, 0.3> }
  rotate y*35 translate <1.2, 0, 0>
}
