// nurbs_trims.inc: trim loops and trimmed faces for nsc's nurbs_patch (trimmed_by { }).
//
// A trimmed patch renders the (u, v) from which a ray crosses its loops an odd number of times
// (docs/language.md, nurbs_patch). A hole in the whole patch therefore needs the patch's
// rectangle as a loop too; a CAD face gives its outer loop and its holes.
//
//   NURBS_Trim_Rect(U0, V0, U1, V1)
//       A loop along the rectangle [U0, U1] x [V0, V1] (one order-2 curve).
//   NURBS_Trim_Circle(U, V, R)
//       A loop along the circle of radius R about (U, V): 9 rational quadratic points.
//   NURBS_Plate_With_Holes(W, D, N, Holes)
//       The flat plate from <0, 0, 0> to <W, D, 0> (u along x, v along y, in scene units) with
//       N round holes, Holes[i] = <x, y, r>.
//   NURBS_Fillet_Face(R, L, Cut)
//       A quarter-cylinder fillet of radius R along +z from 0 to L, joining the plane y = 0
//       (at x = R) to the plane x = 0 (at y = R), axis through <R, R, 0>; its two ends are
//       mitred where it meets the neighbouring faces: u runs around the arc, v along z, and the
//       loop is (0, 0) (1, Cut) (1, 1) (0, 1 - Cut).
#ifndef (NURBS_Trims_Inc_Temp)
#declare NURBS_Trims_Inc_Temp = version;
#version 3.7;

#include "nurbs.inc"

#macro NURBS_Trim_Rect(U0, V0, U1, V1)
  loop { nurbs_curve { order 2 points { <U0, V0> <U1, V0> <U1, V1> <U0, V1> <U0, V0> } } }
#end

#macro NURBS_Trim_Circle(U, V, R)
  #if (R <= 0)
    #error "NURBS_Trim_Circle: the radius must be > 0"
  #end
  loop { nurbs_curve { order 3 knots { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 }
    points {
      #local I = 0;
      #while (I < 9)
        #local C = NURBS_Circle_Points[I];
        <U + R * C.x, V + R * C.y, C.t>
        #local I = I + 1;
      #end
    }
  } }
#end

#macro NURBS_Plate_With_Holes(W, D, N, Holes)
  nurbs_patch {
    order <2, 2> size <2, 2>
    u_knots { 0, 0, W, W } v_knots { 0, 0, D, D }
    points { <0, 0, 0> <W, 0, 0> <0, D, 0> <W, D, 0> }
    trimmed_by {
      NURBS_Trim_Rect(0, 0, W, D)
      #local I = 0;
      #while (I < N)
        NURBS_Trim_Circle(Holes[I].x, Holes[I].y, Holes[I].z)
        #local I = I + 1;
      #end
    }
  }
#end

#macro NURBS_Fillet_Face(R, L, Cut)
  #local FW = sqrt(0.5);
  nurbs_patch {
    order <3, 2> size <3, 2>
    points {
      <R, 0, 0, 1> <0, 0, 0, FW> <0, R, 0, 1>
      <R, 0, L, 1> <0, 0, L, FW> <0, R, L, 1>
    }
    trimmed_by {
      loop { nurbs_curve { order 2 points { <0, 0> <1, Cut> <1, 1> <0, 1 - Cut> <0, 0> } } }
    }
  }
#end

#end
