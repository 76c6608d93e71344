// hollow and fog: a ray through a transparent object that is not hollow sees no fog inside it;
// a hollow one is filled with the fog (left: hollow, right: not; a CSG union made hollow passes
// it to its parts).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> }
light_source { <-3, 5, -4> color rgb 1 }
fog { distance 9 color rgb <0.9, 0.9, 0.9> }
plane { y, 0 pigment { checker rgb 1 rgb 0.2 } }
box { <-20, 0, 3>, <20, 20, 4> pigment { rgb <0.1, 0.2, 0.6> } }
#declare Glass = material { texture { pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } }
                            interior { ior 1 } }
sphere { <-1.6, 1, 0>, 1 material { Glass } hollow }
sphere { <1.6, 1, 0>, 1 material { Glass } }
union { box { <-0.5, 0.2, -2>, <0.5, 0.9, -1> } box { <-0.5, 1.1, -2>, <0.5, 1.8, -1> }
        material { Glass } hollow }
