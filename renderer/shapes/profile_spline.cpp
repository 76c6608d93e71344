#include "renderer/shapes/profile_spline.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

using scene::SplineKind;

// Below this |dy| a ray counts as horizontal, below this dx^2 + dz^2 as parallel to the axis.
constexpr double kFlat = 1e-12;
constexpr double kAxial = 1e-24;

void Extend(SplineSegment& s, glm::dvec2 p) {
    s.xMin = std::min(s.xMin, p.x);
    s.xMax = std::max(s.xMax, p.x);
    s.yMin = std::min(s.yMin, p.y);
    s.yMax = std::max(s.yMax, p.y);
}

// The bounds of an interpolating piece: its ends and the extremes of x and y inside.
void BoundCurve(SplineSegment& s) {
    const glm::dvec2 p0 = s.At(0);
    s.xMin = s.xMax = p0.x;
    s.yMin = s.yMax = p0.y;
    Extend(s, s.At(1));
    for (int axis = 0; axis < 2; ++axis) {
        double u[2];
        const int n = math::SolveQuadratic(3 * s.a[axis], 2 * s.b[axis], s.c[axis], &u[0], &u[1]);
        for (int i = 0; i < n; ++i)
            if (u[i] >= 0 && u[i] <= 1) Extend(s, s.At(u[i]));
    }
}

}  // namespace

int SplinePointsPerSegment(SplineKind kind) {
    switch (kind) {
        case SplineKind::Linear:
            return 2;
        case SplineKind::Quadratic:
            return 3;
        case SplineKind::Cubic:
        case SplineKind::Bezier:
            break;
    }
    return 4;
}

int SplineDegree(SplineKind kind) {
    return kind == SplineKind::Linear ? 1 : kind == SplineKind::Quadratic ? 2 : 3;
}

SplineSegment MakeSplineSegment(SplineKind kind, const glm::dvec2* p) {
    SplineSegment g;
    switch (kind) {
        case SplineKind::Linear:
            g.c = p[1] - p[0];
            g.d = p[0];
            break;
        case SplineKind::Quadratic:
            g.b = 0.5 * p[0] - p[1] + 0.5 * p[2];
            g.c = 0.5 * (p[2] - p[0]);
            g.d = p[1];
            break;
        case SplineKind::Cubic:
            g.a = -0.5 * p[0] + 1.5 * p[1] - 1.5 * p[2] + 0.5 * p[3];
            g.b = p[0] - 2.5 * p[1] + 2.0 * p[2] - 0.5 * p[3];
            g.c = 0.5 * (p[2] - p[0]);
            g.d = p[1];
            break;
        case SplineKind::Bezier:
            g.a = p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0];
            g.b = 3.0 * p[2] - 6.0 * p[1] + 3.0 * p[0];
            g.c = 3.0 * (p[1] - p[0]);
            g.d = p[0];
            g.xMin = g.xMax = p[0].x;
            g.yMin = g.yMax = p[0].y;
            for (int k = 1; k < 4; ++k) Extend(g, p[k]);
            return g;
    }
    BoundCurve(g);
    return g;
}

int CubicRootsInUnit(const double* c, double value, double* roots) {
    const double shifted[4] = {c[0] - value, c[1], c[2], c[3]};
    return math::SolvePolynomial(shifted, 0.0, 1.0, roots);
}

bool ClipToCylinder(const glm::dvec3& p, const glm::dvec3& d, double radius, double y0, double y1,
                    double& lo, double& hi) {
    const double pad = 1e-9 * (1 + std::max({std::abs(y0), std::abs(y1), radius}));
    y0 -= pad;
    y1 += pad;
    radius += pad;
    if (std::abs(d.y) < kFlat) {
        if (p.y < y0 || p.y > y1) return false;
    } else {
        double k0 = (y0 - p.y) / d.y, k1 = (y1 - p.y) / d.y;
        if (k0 > k1) std::swap(k0, k1);
        lo = std::max(lo, k0);
        hi = std::min(hi, k1);
    }
    const double q = d.x * d.x + d.z * d.z, m = d.x * p.x + d.z * p.z;
    const double c = p.x * p.x + p.z * p.z - radius * radius;
    if (q < kAxial) {
        if (c > 0) return false;
    } else {
        const double disc = m * m - q * c;
        if (disc < 0) return false;
        const double root = std::sqrt(disc);
        lo = std::max(lo, (-m - root) / q);
        hi = std::min(hi, (-m + root) / q);
    }
    return lo <= hi;
}

double TurnFraction(double x, double z) {
    double theta = std::atan2(z, x) / (2 * M_PI);
    if (theta < 0) theta += 1;
    return theta >= 1 ? 0.0 : theta;
}

}  // namespace nsc::shapes
