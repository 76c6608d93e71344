// uv_mapping on a sphere: the image covers POV-Ray's (u, v) of the sphere (u round from +x
// towards +z, v from the south pole up); the object's scale and rotation carry it along.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0, 0> }
light_source { <-3, 4, -5> color rgb 1 }
sphere { 0, 1
  texture { uv_mapping pigment { image_map { png "world.png" interpolate 2 } }
            finish { ambient 0.3 diffuse 0.7 } }
  scale 2 rotate y * 30
}
