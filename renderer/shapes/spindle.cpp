#include "renderer/shapes/spindle.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/math/roots.h"

namespace nsc::shapes {

namespace {

// Below this ratio of a to r the spindle is a sphere (POV-Ray's lemon tests 1e-10 absolute,
// for a lemon of height 1).
constexpr double kSphereRatio = 1e-10;

}  // namespace

glm::dvec3 Spindle::Normal(const glm::dvec3& p) const {
    const double h = std::sqrt(p.x * p.x + p.z * p.z);
    // From the circle's centre, on the far side of the axis, to the point.
    const double grow = h > 0 ? 1.0 + a / h : 1.0;
    return glm::normalize(glm::dvec3(p.x * grow, p.y - c, p.z * grow));
}

int Spindle::Crossings(const glm::dvec3& o, const glm::dvec3& d, double lo, double hi, double* s,
                       glm::dvec3* normals) const {
    const glm::dvec3 q = o - glm::dvec3(0, c, 0);
    // Move the origin to the point of the line nearest the centre: small coordinates, no
    // cubic term (as the torus does).
    const double s0 = -glm::dot(q, d);
    const glm::dvec3 m = q + s0 * d;
    const double c0 = glm::dot(m, m);
    const double bound = a + r;
    if (c0 >= bound * bound) return 0;
    const double half = std::sqrt(bound * bound - c0) * (1 + 1e-9);
    const double from = std::max(-half, lo - s0), to = std::min(half, hi - s0);
    if (!(from < to)) return 0;
    double roots[4];
    int nr = 0;
    if (a <= kSphereRatio * r) {
        if (c0 >= r * r) return 0;
        const double k = std::sqrt(r * r - c0);
        for (const double t : {-k, k})
            if (t > from && t < to) roots[nr++] = t;
    } else {
        const double K = c0 + a * a - r * r;
        const double R4 = 4 * a * a;
        const double coeffs[5] = {K * K - R4 * (m.x * m.x + m.z * m.z),
                                  -2 * R4 * (m.x * d.x + m.z * d.z),
                                  2 * K - R4 * (d.x * d.x + d.z * d.z), 0.0, 1.0};
        nr = math::SolvePolynomial(coeffs, from, to, roots);
    }
    int n = 0;
    for (int i = 0; i < nr; ++i) {
        const glm::dvec3 p = m + roots[i] * d;  // relative to (0, c, 0)
        const double y = p.y + c;
        if (!(y > y0 && y < y1)) continue;
        const double h = std::sqrt(p.x * p.x + p.z * p.z);
        const double far = (h + a) * (h + a) + p.y * p.y - r * r;
        const double near = (h - a) * (h - a) + p.y * p.y - r * r;
        if (std::fabs(far) > std::fabs(near)) continue;  // the apple, not the lemon
        s[n] = roots[i] + s0;
        normals[n] = Normal(p + glm::dvec3(0, c, 0));
        ++n;
    }
    return n;
}

bool Spindle::Inside(const glm::dvec3& p) const {
    if (!(p.y > y0 && p.y < y1)) return false;
    const double h = std::sqrt(p.x * p.x + p.z * p.z);
    return (h + a) * (h + a) + (p.y - c) * (p.y - c) < r * r;
}

double Spindle::MaxRadius() const {
    // Widest at the centre's height; else at the band's end nearer it.
    const double y = std::clamp(c, y0, y1);
    return std::max(0.0, std::sqrt(std::max(0.0, r * r - (y - c) * (y - c))) - a);
}

}  // namespace nsc::shapes
