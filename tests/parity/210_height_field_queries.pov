// height_field { function W, H { F } }: trace() over a grid of points from above and from the
// side (POV-Ray's two triangles a cell, 16-bit heights, the function's rows reversed), the
// flat normals, water_level's cut, inside() below and above the surface, the extents.
#version 3.7;
#declare H = height_field { function 17, 13 { 0.5 + 0.3 * sin(x * 7) * cos(y * 5) + 0.1 * x } }
#declare W = height_field { function 17, 13 { 0.5 + 0.3 * sin(x * 7) * cos(y * 5) } water_level 0.45 scale <3, 2, 2> rotate y * 30 }
#declare S = seed(5);
#declare I = 0;
#while (I < 40)
  #declare P = <rand(S), 3, rand(S)>;
  #declare N = <0, 0, 0>;
  #declare Q = trace(H, P, <0.2 * (rand(S) - 0.5), -1, 0.2 * (rand(S) - 0.5)>, N);
  #debug concat("down ", vstr(3, Q, ",", 0, 7), " ", vstr(3, N, ",", 0, 6), "\n")
  #declare Q = trace(H, <-1, 0.3 + 0.5 * rand(S), rand(S)>, <1, 0.1 * rand(S), 0.2 * rand(S) - 0.1>, N);
  #debug concat("side ", vstr(3, Q, ",", 0, 7), " ", vstr(3, N, ",", 0, 6), "\n")
  #declare Q = trace(W, vrotate(<3 * rand(S), 4, 2 * rand(S)>, y * 30), <0, -1, 0>, N);
  #debug concat("water ", vstr(3, Q, ",", 0, 7), " ", vstr(3, N, ",", 0, 6), "\n")
  #declare R = <rand(S), rand(S), rand(S)>;
  #debug concat("inside ", str(inside(H, R), 0, 0), " ", str(inside(W, R * 2), 0, 0), "\n")
  #declare I = I + 1;
#end
#debug concat(vstr(3, min_extent(H), ",", 0, 6), " ", vstr(3, max_extent(H), ",", 0, 6), "\n")
