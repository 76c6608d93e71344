// Extending a B-spline surface's parameter domain by continuing its end spans.
#pragma once

#include <Geom_BSplineSurface.hxx>

namespace nsc::cad {

/// The same surface on the larger domain [u0,u1] x [v0,v1] (containing its own): each end span
/// continued as the polynomial (rational) it is, which is how OpenCASCADE evaluates a B-spline
/// beyond its domain. The surface must be clamped and non-periodic. Null when the continuation
/// would need a weight <= 0.
///
/// Some files' pcurves run a little outside their surface's domain; a patch ends at its domain,
/// so without this the face would stop short of its edge there.
Handle(Geom_BSplineSurface) ExtendDomain(const Handle(Geom_BSplineSurface) & surface, double u0,
                                         double u1, double v0, double v1);

}  // namespace nsc::cad
