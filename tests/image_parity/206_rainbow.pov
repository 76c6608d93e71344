// A rainbow: the colour map spread across `width` degrees at `angle` from the antisolar
// direction, faded out towards the ends of its arc; in front of near objects it is weaker
// (1 - exp(-depth / distance)).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 2, 0> angle 90 }
light_source { <-4, 8, -6> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
rainbow {
  angle 40 width 8 distance 1e3
  direction <0, -0.2, 1> up y
  arc_angle 120 falloff_angle 60
  color_map {
    [0.0 rgbf <1, 0, 0, 0.5>] [0.2 rgbf <1, 0.5, 0, 0.5>] [0.4 rgbf <1, 1, 0, 0.5>]
    [0.6 rgbf <0, 1, 0, 0.5>] [0.8 rgbf <0, 0, 1, 0.5>] [1.0 rgbt <0.5, 0, 1, 0.8>]
  }
}
plane { y, 0 pigment { checker rgb <0.8, 0.8, 0.8> rgb <0.2, 0.3, 0.2> } }
box { <2, 0, 4>, <6, 6, 5> pigment { rgb <0.6, 0.6, 0.6> } }
