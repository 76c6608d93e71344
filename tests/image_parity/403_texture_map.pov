// texture_map: a gradient choosing among textures with their own pigments and finishes,
// each entry lit whole and mixed between entries; a checker of textures on the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0.6, 0> }
light_source { <-3, 6, -4> color rgb 1 }
#declare Shiny = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.9 phong_size 20 } }
#declare Matte = texture { pigment { bozo color_map { [0 rgb <0.1, 0.3, 0.8>] [1 rgb 0.9] } scale 0.2 }
                           finish { diffuse 0.9 ambient 0.05 } }
plane { y, 0 texture { checker texture { Matte } texture { pigment { rgb 0.8 } finish { ambient 0.3 } } } }
sphere { <0, 1, 0>, 1
  texture { gradient y texture_map { [0.3 Shiny] [0.7 Matte] } scale 2 translate -y turbulence 0.1 }
}
