// The 2-D splines of the shapes that turn or sweep a profile: lathe, prism and sor.
//
// Design note. POV-Ray gives the lathe and the prism the same four spline types and stores each
// piece as one cubic per coordinate on u in [0, 1]: linear pieces join two points, quadratic
// ones take the slope at their start from the point before, cubic ones (Catmull-Rom) take both
// end slopes from the neighbours, Bezier ones are four control points. MakeSplineSegment builds
// one piece with its bounding rectangle, and the shapes walk the points their own way (the
// lathe piece after piece, the prism with its sub-polygons). The sor's spline is of another
// kind (r^2 as a cubic of the height, SorSegment in sor.h), but it shares the root finding and
// the bounding cylinder here.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::shapes {

/// One piece: x(u) = a.x u^3 + b.x u^2 + c.x u + d.x, y(u) likewise, u in [0, 1], with the
/// bounding rectangle of the piece (its extremes; for a Bezier piece its control hull).
struct SplineSegment {
    glm::dvec2 a{0}, b{0}, c{0}, d{0};
    double xMin = 0, xMax = 0, yMin = 0, yMax = 0;
    glm::dvec2 At(double u) const { return ((a * u + b) * u + c) * u + d; }
    glm::dvec2 Slope(double u) const { return (3.0 * a * u + 2.0 * b) * u + c; }
};

/// How many points one piece of `kind` reads: 2, 3, 4 or 4.
int SplinePointsPerSegment(scene::SplineKind kind);
/// The degree of the pieces' polynomials: 1, 2 or 3.
int SplineDegree(scene::SplineKind kind);

/// The piece of `kind` from the points p[0] .. p[SplinePointsPerSegment(kind) - 1]: a linear
/// one from p[0] to p[1], a quadratic one from p[1] to p[2] (leaving p[1] along p[2] - p[0]),
/// a cubic one from p[1] to p[2], a Bezier one from p[0] to p[3].
SplineSegment MakeSplineSegment(scene::SplineKind kind, const glm::dvec2* p);

/// The real roots in [0, 1] of c[0] + c[1] u + c[2] u^2 + c[3] u^3 = value; their count.
int CubicRootsInUnit(const double* c, double value, double* roots);

/// Narrows [lo, hi] (distances along the unit direction d from p) to where the ray is inside
/// the cylinder about the y axis of the given radius between heights y0 and y1 (widened by a
/// little rounding room); false when nothing is left.
bool ClipToCylinder(const glm::dvec3& p, const glm::dvec3& d, double radius, double y0, double y1,
                    double& lo, double& hi);

/// The angle of (x, z) about the y axis from +x towards +z, as a fraction of a turn in [0, 1):
/// the u of POV-Ray's lathe and sor.
double TurnFraction(double x, double z);

}  // namespace nsc::shapes
