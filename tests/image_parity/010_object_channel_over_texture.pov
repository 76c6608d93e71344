// An object's pigment, normal or finish block of modifiers changes the object's texture as it
// stands there, moved by the transforms before it (POV-Ray parses it over that texture): the
// spheres keep T's reflection and checker, scaled after their translation.
#version 3.7; global_settings { assumed_gamma 1.0 }
camera { location <0,0,-4> look_at 0 }
light_source { <2,5,-3> rgb 1 }
plane { y, -1 pigment { checker rgb 1 rgb 0 } }
#declare T = texture { pigment { checker rgb <1,0,0> rgb <0,0,1> scale 0.5 }
                       normal { bumps 1 scale 0.2 } finish { reflection 0.5 ambient 0.3 } }
#declare S = sphere { 0, 0.6 texture { T } }
sphere { <-1.2,0,0>, 0.6 texture { T } finish { phong 1 } }
object { S translate <0,0.2,0> normal { scale 3 } }
object { S translate <1.2,0.1,0> pigment { scale 0.4 } }
sphere { <0,-0.7,-1>, 0.3 texture { T scale 0.5 translate <0.1,0,0> pigment { rotate z*30 } } }
