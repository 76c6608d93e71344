// superellipsoid { <e, n> }: a rounded box, a cylinder-like shape, an octahedron and a star
// (exponents above 2), with highlights that show the normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
background { rgb <0.1, 0.1, 0.3> }
#declare F = finish { phong 0.7 phong_size 30 }
superellipsoid { <0.2, 0.3> pigment { rgb <1, 0.3, 0.2> } finish { F } rotate <20, 30, 0> translate <-1.6, 0.9, 0> scale 0.8 }
superellipsoid { <1, 0.2> pigment { rgb <0.3, 1, 0.3> } finish { F } rotate <-60, 10, 0> translate <1.6, 0.9, 0> scale 0.8 }
superellipsoid { <1, 1> pigment { rgb <0.3, 0.5, 1> } finish { F } rotate <10, 40, 0> translate <-1.6, -1, 0> scale 0.8 }
superellipsoid { <2.5, 3> pigment { rgb <1, 1, 0.3> } finish { F } rotate <30, 20, 10> translate <1.6, -1, 0> scale 0.8 }
