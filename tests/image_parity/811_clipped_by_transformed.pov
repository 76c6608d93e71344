// clipped_by moves with the object's later transforms: a clipped torus, declared once, placed
// three times turned and moved; a clip with its own transform after its objects.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <3, 8, -6> color rgb 1 }
plane { y, 0 pigment { rgb 0.7 } }
#declare T = torus { 0.8, 0.25
  clipped_by { plane { x, 0 } plane { z, 0.2 } rotate y * 20 }
  pigment { rgb <0.9, 0.7, 0.2> }
}
object { T translate <-2, 0.3, 0> }
object { T rotate x * 90 translate <0, 1, 0> }
object { T rotate <30, 120, 0> scale 1.2 translate <2, 0.9, 0> }
