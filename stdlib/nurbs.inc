// nurbs.inc: building blocks for nsc's nurbs_patch (POV-Ray 3.7 scene language).
//
// Every macro in the nsc NURBS library ends in NURBS_Patch, which writes one
//   nurbs_patch { order <OU,OV> size <NU,NV> u_knots {...} v_knots {...} points {...} }
// from declared arrays. Control points are <x, y, z, w>: the Euclidean position and its
// weight w > 0 (not premultiplied), stored u fastest: P[i + j*NU] is the point (i, j).
//
// Conventions shared by all builders (and by nsc's C++ kernel, renderer/nurbs/primitives.h):
// surfaces of revolution turn about their axis A starting at the reference direction E1 and
// moving towards A x E1 (vcross(A, E1)); for the default axis +y and E1 = +x that is from +x
// towards -z. With a profile whose height grows along A on its outer side, the normal
// Su x Sv points outwards.
#ifndef (NURBS_Inc_Temp)
#declare NURBS_Inc_Temp = version;
#version 3.7;

// Emits one nurbs_patch. OU, OV: orders (degree + 1); NU, NV: point counts; UK: array of
// NU+OU knots; VK: array of NV+OV knots; P: array of NU*NV points <x, y, z, w>.
#macro NURBS_Patch(OU, OV, NU, NV, UK, VK, P)
  nurbs_patch {
    order <OU, OV>
    size <NU, NV>
    u_knots UK
    v_knots VK
    points P
  }
#end

// The full unit circle as a rational quadratic NURBS (The NURBS Book A7.1): 9 points
// <x, y, 0, w> counter-clockwise from <1, 0>, weights 1, sqrt(1/2), 1, ...
#declare NURBS_Circle_Order = 3;
#declare NURBS_Circle_Count = 9;
#declare NURBS_Circle_Knots = array[12] {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1}
#declare NURBS_Circle_Points = array[9] {
  <1, 0, 0, 1>, <1, 1, 0, sqrt(0.5)>, <0, 1, 0, 1>, <-1, 1, 0, sqrt(0.5)>, <-1, 0, 0, 1>,
  <-1, -1, 0, sqrt(0.5)>, <0, -1, 0, 1>, <1, -1, 0, sqrt(0.5)>, <1, 0, 0, 1>
}

// A half circle from angle -90 to +90 degrees: 5 points <x, y, 0, w>, knots below.
#declare NURBS_Semicircle_Points = array[5] {
  <0, -1, 0, 1>, <1, -1, 0, sqrt(0.5)>, <1, 0, 0, 1>, <1, 1, 0, sqrt(0.5)>, <0, 1, 0, 1>
}
#declare NURBS_Semicircle_Knots = array[8] {0, 0, 0, 0.5, 0.5, 1, 1, 1}

// A straight segment: order 2, knots {0, 0, 1, 1}.
#declare NURBS_Line_Knots = array[4] {0, 0, 1, 1}

// A unit vector perpendicular to A (A need not be unit): +x unless A is nearly along x.
#macro NURBS_Perpendicular(A)
  #local NURBS_An = vnormalize(A);
  #if (abs(NURBS_An.x) < 0.9)
    #local NURBS_R = <1, 0, 0>;
  #else
    #local NURBS_R = <0, 0, 1>;
  #end
  vnormalize(NURBS_R - vdot(NURBS_R, NURBS_An) * NURBS_An)
#end

#version NURBS_Inc_Temp;
#end
