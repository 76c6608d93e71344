// text { internal N }: POV-Ray 3.7's built-in fonts are the four TrueType fonts of
// povray-includes; their text has the same extents as with the font files (5 decimals: POV-Ray keeps boxes
// in single precision).
#for (N, 0, 3)
  #declare T = text { internal N "POV-Ray 3.7" 0.5, 0.1 * x }
  #debug concat(vstr(3, min_extent(T), ",", 0, 5), " ", vstr(3, max_extent(T), ",", 0, 5), "\n")
#end
#declare U = text { ttf "timrom.ttf" "POV-Ray 3.7" 0.5, 0.1 * x }
#debug concat(vstr(3, min_extent(U), ",", 0, 5), " ", vstr(3, max_extent(U), ",", 0, 5), "\n")
