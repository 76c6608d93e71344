// nurbs_builders.inc: generic NURBS surface builders for nsc (POV-Ray 3.7 scene language).
//
// Curves are given as three things: the order, the number of points N, an array of N+Order
// knots and an array of N points <x, y, z, w> (weight w > 0, not premultiplied).
//
//   NURBS_Revolve(Order, N, Knots, Profile)
//       Full turn of a profile about +y through the origin. Profile points are <r, h, 0, w>:
//       r the distance from the axis, h the height. Result: size <9, N>, order <3, Order>.
//   NURBS_Revolve_Axis(Base, Axis, Ref, Order, N, Knots, Profile)
//       The same about the axis through Base along Axis; r is measured from the axis starting
//       in the direction of Ref (projected perpendicular to Axis), h along Axis.
//   NURBS_Extrude(Order, N, Knots, Curve, Dir)
//       The curve swept along the vector Dir: size <N, 2>, v from the curve to curve + Dir.
//   NURBS_Ruled(Order, N, Knots, CurveA, CurveB)
//       The ruled surface between two compatible curves (same order, count and knots).
//   NURBS_Loft(Order, N, Knots, M, Curves, VOrder)
//       A surface through M compatible curves (Curves[M][N]), interpolated across them with
//       degree min(VOrder, M) - 1 in v (chord-length parameters, averaged knots: The NURBS
//       Book 9.2.1). Rational curves are interpolated in homogeneous form, so each curve is
//       reproduced exactly; give them the same weights, or interpolated weights may drop to 0.
//
// All of them emit one nurbs_patch; wrap it in object { ... } to add a texture or transform.
#ifndef (NURBS_Builders_Inc_Temp)
#declare NURBS_Builders_Inc_Temp = version;
#version 3.7;

#include "nurbs.inc"

#macro NURBS_Revolve_Axis(Base, Axis, Ref, Order, N, Knots, Profile)
  #if (vlength(Axis) <= 0)
    #error "NURBS_Revolve_Axis: the axis has zero length"
  #end
  #local RA = vnormalize(Axis);
  #local RE1 = Ref - vdot(Ref, RA) * RA;
  #if (vlength(RE1) <= 1e-12 * vlength(Ref))
    #error "NURBS_Revolve_Axis: Ref is parallel to the axis"
  #end
  #local RE1 = vnormalize(RE1);
  #local RE2 = vcross(RA, RE1);
  #local RP = array[9 * N];
  #local J = 0;
  #while (J < N)
    #local Q = Profile[J];
    #local I = 0;
    #while (I < 9)
      #local C = NURBS_Circle_Points[I];
      #local X = Base + Q.x * (C.x * RE1 + C.y * RE2) + Q.y * RA;
      #local RP[I + 9 * J] = <X.x, X.y, X.z, C.t * Q.t>;
      #local I = I + 1;
    #end
    #local J = J + 1;
  #end
  NURBS_Patch(3, Order, 9, N, NURBS_Circle_Knots, Knots, RP)
#end

#macro NURBS_Revolve(Order, N, Knots, Profile)
  NURBS_Revolve_Axis(<0, 0, 0>, <0, 1, 0>, <1, 0, 0>, Order, N, Knots, Profile)
#end

#macro NURBS_Ruled(Order, N, Knots, CurveA, CurveB)
  #local RP = array[2 * N];
  #local I = 0;
  #while (I < N)
    #local RP[I] = CurveA[I];
    #local RP[I + N] = CurveB[I];
    #local I = I + 1;
  #end
  NURBS_Patch(Order, 2, N, 2, Knots, NURBS_Line_Knots, RP)
#end

#macro NURBS_Extrude(Order, N, Knots, Curve, Dir)
  #local ED = Dir + <0, 0, 0>;
  #local EB = array[N];
  #local I = 0;
  #while (I < N)
    #local EB[I] = Curve[I] + <ED.x, ED.y, ED.z, 0>;
    #local I = I + 1;
  #end
  NURBS_Ruled(Order, N, Knots, Curve, EB)
#end

#macro NURBS_Loft(Order, N, Knots, M, Curves, VOrder)
  #if (M < 2)
    #error "NURBS_Loft: needs at least 2 curves"
  #end
  #local LQ = min(VOrder, M) - 1;  // degree across the curves
  #if (LQ < 1)
    #error "NURBS_Loft: VOrder must be at least 2"
  #end
  // Chord-length parameters from the mean distance between corresponding points.
  #local LT = array[M];
  #local LT[0] = 0;
  #local K = 1;
  #while (K < M)
    #local D = 0;
    #local I = 0;
    #while (I < N)
      #local A = Curves[K][I];
      #local B = Curves[K - 1][I];
      #local D = D + vlength(<A.x - B.x, A.y - B.y, A.z - B.z>);
      #local I = I + 1;
    #end
    #local LT[K] = LT[K - 1] + D / N;
    #local K = K + 1;
  #end
  #local Total = LT[M - 1];
  #local K = 1;
  #while (K < M)
    #if (Total > 0)
      #local LT[K] = LT[K] / Total;
    #else
      #local LT[K] = K / (M - 1);
    #end
    #local K = K + 1;
  #end
  #local LT[M - 1] = 1;
  // Averaged knots (Eq. 9.8), clamped.
  #local NK = M + LQ + 1;
  #local LV = array[NK];
  #local K = 0;
  #while (K <= LQ)
    #local LV[K] = 0;
    #local LV[NK - 1 - K] = 1;
    #local K = K + 1;
  #end
  #local K = 1;
  #while (K <= M - 1 - LQ)
    #local S = 0;
    #local I = K;
    #while (I <= K + LQ - 1)
      #local S = S + LT[I];
      #local I = I + 1;
    #end
    #local LV[K + LQ] = S / LQ;
    #local K = K + 1;
  #end
  // The collocation matrix LA[k][l] = N_{l,LQ}(LT[k]) by the Cox-de Boor triangle.
  #local LA = array[M][M];
  #local LB = array[NK];
  #local K = 0;
  #while (K < M)
    #local T = LT[K];
    #local L = 0;
    #while (L < NK - 1)
      #local LB[L] = 0;
      #if ((LV[L] <= T & T < LV[L + 1]) | (T = 1 & LV[L] < 1 & LV[L + 1] = 1))
        #local LB[L] = 1;
      #end
      #local L = L + 1;
    #end
    #local P = 1;
    #while (P <= LQ)
      #local L = 0;
      #while (L < NK - 1 - P)
        #local V = 0;
        #if (LV[L + P] > LV[L])
          #local V = V + (T - LV[L]) / (LV[L + P] - LV[L]) * LB[L];
        #end
        #if (LV[L + P + 1] > LV[L + 1])
          #local V = V + (LV[L + P + 1] - T) / (LV[L + P + 1] - LV[L + 1]) * LB[L + 1];
        #end
        #local LB[L] = V;
        #local L = L + 1;
      #end
      #local P = P + 1;
    #end
    #local L = 0;
    #while (L < M)
      #local LA[K][L] = LB[L];
      #local L = L + 1;
    #end
    #local K = K + 1;
  #end
  // Right-hand sides: the curves' homogeneous points (w x, w y, w z, w).
  #local LH = array[M][N];
  #local K = 0;
  #while (K < M)
    #local I = 0;
    #while (I < N)
      #local C = Curves[K][I];
      #local LH[K][I] = <C.x * C.t, C.y * C.t, C.z * C.t, C.t>;
      #local I = I + 1;
    #end
    #local K = K + 1;
  #end
  // Gaussian elimination with partial pivoting, all right-hand sides at once.
  #local K = 0;
  #while (K < M)
    #local Piv = K;
    #local R = K + 1;
    #while (R < M)
      #if (abs(LA[R][K]) > abs(LA[Piv][K]))
        #local Piv = R;
      #end
      #local R = R + 1;
    #end
    #if (abs(LA[Piv][K]) < 1e-14)
      #error "NURBS_Loft: the curves give a singular interpolation system"
    #end
    #if (Piv != K)
      #local L = 0;
      #while (L < M)
        #local Tmp = LA[K][L];
        #local LA[K][L] = LA[Piv][L];
        #local LA[Piv][L] = Tmp;
        #local L = L + 1;
      #end
      #local I = 0;
      #while (I < N)
        #local Tmp4 = LH[K][I];
        #local LH[K][I] = LH[Piv][I];
        #local LH[Piv][I] = Tmp4;
        #local I = I + 1;
      #end
    #end
    #local R = K + 1;
    #while (R < M)
      #local F = LA[R][K] / LA[K][K];
      #if (F != 0)
        #local L = K;
        #while (L < M)
          #local LA[R][L] = LA[R][L] - F * LA[K][L];
          #local L = L + 1;
        #end
        #local I = 0;
        #while (I < N)
          #local LH[R][I] = LH[R][I] - F * LH[K][I];
          #local I = I + 1;
        #end
      #end
      #local R = R + 1;
    #end
    #local K = K + 1;
  #end
  #local K = M - 1;
  #while (K >= 0)
    #local I = 0;
    #while (I < N)
      #local S = LH[K][I];
      #local L = K + 1;
      #while (L < M)
        #local S = S - LA[K][L] * LH[L][I];
        #local L = L + 1;
      #end
      #local LH[K][I] = S / LA[K][K];
      #local I = I + 1;
    #end
    #local K = K - 1;
  #end
  // Back to Euclidean points with weights, u fastest.
  #local LP = array[N * M];
  #local K = 0;
  #while (K < M)
    #local I = 0;
    #while (I < N)
      #local H = LH[K][I];
      #if (H.t <= 0)
        #error "NURBS_Loft: an interpolated weight is not positive; give the curves equal weights"
      #end
      #local LP[I + N * K] = <H.x / H.t, H.y / H.t, H.z / H.t, H.t>;
      #local I = I + 1;
    #end
    #local K = K + 1;
  #end
  NURBS_Patch(Order, LQ + 1, N, M, Knots, LV, LP)
#end

#version NURBS_Builders_Inc_Temp;
#end
