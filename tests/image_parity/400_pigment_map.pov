// pigment_map: a gradient choosing among patterned pigments, each evaluated at the map's
// point (after its transform and turbulence) and mixed between entries.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
#declare Stripes = pigment { gradient y color_map { [0 rgb <1, 0.2, 0>] [1 rgb <1, 1, 0.3>] } scale 0.2 }
#declare Spots = pigment { bozo color_map { [0 rgb <0, 0.2, 0.8>] [1 rgb 1] } scale 0.3 }
plane { y, 0
  pigment { gradient x pigment_map { [0.2 Stripes] [0.5 rgb <0.2, 0.6, 0.2>] [0.8 Spots] }
            scale 2 turbulence 0.2 }
}
sphere { <0, 1, 0>, 1
  pigment { spherical pigment_map { [0 Spots] [0.6 Stripes] [1 Stripes] } translate y }
  finish { phong 0.5 }
}
