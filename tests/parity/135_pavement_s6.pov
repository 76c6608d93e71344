// pavement number_of_sides 6: every paver (number_of_tiles and pattern) at 10 points, each
// with one of the exterior, interior and form values by turns, then one paver with every
// exterior, interior and form at 12 points; through the red of a gray-ramp pigment
// (POV-Ray 3.7.0 takes pavement in pigments, not in pattern { }).
#version 3.7;
#declare S = seed(135);
#declare Shapes = array[5] {1, 1, 3, 7, 22}
#macro Show(T, N, E, I, Fo, Count)
  #local F = function { pigment { pavement number_of_sides 6 number_of_tiles T pattern N
    exterior E interior I form Fo color_map { [0 rgb 0] [1 rgb 1] } } }
  #local K = 0;
  #while (K < Count)
    #local P = <rand(S) * 12 - 6, 0, rand(S) * 12 - 6>;
    #debug concat(str(T, 0, 0), " ", str(N, 0, 0), " ", str(E, 0, 0), str(I, 0, 0), str(Fo, 0, 0),
                  " ", str(F(P.x, P.y, P.z).red, 0, 9), "\n")
    #local K = K + 1;
  #end
#end
#declare C = 0;
#for (T, 1, 5)
  #for (N, 1, Shapes[T - 1])
    Show(T, N, mod(C, 3), mod(C + 1, 3), mod(C, 4), 10)
    #declare C = C + 1;
  #end
#end
#for (E, 0, 2)
  #for (I, 0, 2)
    #for (Fo, 0, 3)
      Show(4, 5, E, I, Fo, 12)
    #end
  #end
#end
