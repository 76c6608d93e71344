// cubic { <20 coefficients> }: the surface y = x^3 - 3xz^2 inside a sphere, with sturm.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -3.5> look_at <0, 0, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, -1.5 pigment { checker rgb 0.8 rgb 0.3 } }
intersection {
  cubic { < 1, 0, 0, 0, 0, 0, 0, -3, 0, 0,
    0, 0, 0, 0, 0, -1, 0, 0, 0, 0 > sturm }
  sphere { 0, 1.1 }
  pigment { rgb <0.4, 0.6, 0.9> }
  finish { phong 0.5 }
  rotate <0, -20, 0>
}
