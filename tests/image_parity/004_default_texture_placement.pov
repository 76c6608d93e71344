// An object declared without a texture takes the #default texture in force where it is placed in
// the scene (or where it is given a pigment, finish or normal), not the one of its declaration,
// as POV-Ray: every sphere here is green, the last one with a highlight.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -6> look_at <0, 0, 0> }
light_source { <0, 20, -10> color rgb 1 }
#declare S = sphere { <-2, 0, 0>, 0.8 }
#default { pigment { rgb <1, 0, 0> } }
#declare T = sphere { <0, 0, 0>, 0.8 }
#declare U = object { S translate <0, 1.5, 0> }
#default { pigment { rgb <0, 1, 0> } }
object { S }
object { T }
object { U }
union { object { S translate <0, -1.5, 0> } sphere { <2, 0, 0>, 0.8 } }
object { T finish { phong 0.9 } translate <2, 1.5, 0> }
