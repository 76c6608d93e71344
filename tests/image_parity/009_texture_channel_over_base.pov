// A pigment, normal or finish block of modifiers inside a texture changes the texture's own
// (POV-Ray parses it over them): the finish keeps T's reflection and ambient and gains phong,
// the normal and pigment keep their pattern and take the new scale.
#version 3.7; global_settings { assumed_gamma 1.0 }
camera { location <0,0,-4> look_at 0 }
light_source { <2,5,-3> rgb 1 }
plane { y, -1 pigment { checker rgb 1 rgb 0 } }
#declare T = texture { pigment { checker rgb <1,0,0> rgb <0,0,1> scale 0.5 }
                       normal { bumps 1 scale 0.2 } finish { reflection 0.5 ambient 0.3 } }
sphere { <-1.2,0,0>, 0.6 texture { T finish { phong 1 } } }
sphere { <0,0,0>, 0.6 texture { T normal { scale 3 } } }
sphere { <1.2,0,0>, 0.6 texture { T pigment { scale 0.4 quick_color rgb 1 } } }
