// density_file df3: an 8 x 6 x 4 file of 8-bit voxels whose values are not 0 at its edges,
// over a box face, three ways: no interpolation (left), trilinear (middle), tricubic (right,
// its neighbours wrapping round the grid as POV-Ray's do); a colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <1.6, 0.5, -2> look_at <1.6, 0.5, 0> right 3.3 * x up 1.1 * y }
#declare F = finish { ambient 1 diffuse 0 }
#declare M = color_map { [0 rgb <0, 0, 0.3>] [0.5 rgb <0.9, 0.4, 0.1>] [1 rgb <1, 1, 0.8>] }
#macro Face(I, Interp)
  box { <0, 0, 0>, <1, 1, 0.1>
    pigment { density_file df3 "wave8.df3" interpolate Interp color_map { M } translate -z * 0.3 }
    finish { F } translate x * 1.1 * I }
#end
Face(0, 0)
Face(1, 1)
Face(2, 2)
