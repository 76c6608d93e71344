// uv_mapping on a box: POV-Ray's cube map of the six faces (the image's columns and thirds),
// seen from a corner so three faces show.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.2, 2.0, -3.0> look_at <0, 0, 0> }
light_source { <3, 5, -4> color rgb 1 }
box { <-1, -0.8, -0.9>, <1, 0.8, 0.9>
  texture { uv_mapping pigment { image_map { png "world.png" } }
            finish { ambient 0.4 diffuse 0.6 } }
  rotate y * 15
}
