// uv_mapping on a torus: POV-Ray's (u, v) of a torus (u round the y axis, v round the tube),
// the image repeated three times round by the pigment's scale.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -3> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
torus { 1, 0.4
  texture { uv_mapping pigment { image_map { png "world.png" interpolate 2 } scale <1/3, 1, 1> }
            finish { ambient 0.3 diffuse 0.7 } }
  rotate y * 20
}
