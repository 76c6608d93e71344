// The tests' own evaluation of trim curves and of the even-odd rule over trim loops.
#pragma once

#include <array>
#include <vector>

#include "renderer/cad/cad_model.h"

namespace nsc::cad::test {

/// The curve's parameter domain [knots[order-1], knots[count]].
std::array<double, 2> CurveDomain(const TrimCurve& c);

/// The rational curve at t (de Boor on homogeneous points).
std::array<double, 2> EvaluateCurve(const TrimCurve& c, double t);

/// The loops as closed polylines, `perCurve` segments per curve.
std::vector<std::vector<std::array<double, 2>>> Flatten(const std::vector<TrimLoop>& loops,
                                                        int perCurve);

/// Even-odd over every polyline: inside when a ray from (u,v) crosses an odd number of edges.
bool InsideEvenOdd(const std::vector<std::vector<std::array<double, 2>>>& polylines, double u,
                   double v);

/// The distance from (u,v) to the nearest polyline segment.
double DistanceToPolylines(const std::vector<std::vector<std::array<double, 2>>>& polylines,
                           double u, double v);

}  // namespace nsc::cad::test
