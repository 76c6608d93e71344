#include "renderer/shapes/torus.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"

namespace nsc::shapes {

std::unique_ptr<Shape> TorusShape::Create(const scene::Torus& s) {
    return std::make_unique<TorusShape>(s.major, s.minor);
}

Bounds3 TorusShape::ObjectBounds() const {
    double R = std::abs(major_), r = std::abs(minor_);
    return Bounds3(glm::dvec3(-(R + r), -r, -(R + r)), glm::dvec3(R + r, r, R + r));
}

int TorusShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double R = std::abs(major_), r = std::abs(minor_);
    double dlen = glm::length(ray.direction);
    if (dlen == 0 || r == 0) return 0;
    glm::dvec3 d = ray.direction / dlen;
    // Move the origin to the point of the ray nearest the torus centre: coordinates become
    // small (well-conditioned quartic) and the cubic term vanishes.
    double s0 = -glm::dot(ray.origin, d);
    glm::dvec3 o = ray.origin + s0 * d;
    double c0 = glm::dot(o, o);
    double bound = R + r;
    if (c0 > bound * bound) return 0;
    // Only the chord inside the bounding sphere can hold roots.
    double half = std::sqrt(bound * bound - c0) * (1 + 1e-9);
    double lo = std::max(-half, tMin * dlen - s0);
    double hi = std::min(half, tMax * dlen - s0);
    if (!(lo <= hi)) return 0;
    double K = c0 + R * R - r * r;
    double R4 = 4 * R * R;
    double coeffs[5] = {K * K - R4 * (o.x * o.x + o.z * o.z), -2 * R4 * (o.x * d.x + o.z * d.z),
                        2 * K - R4 * (d.x * d.x + d.z * d.z), 0.0, 1.0};
    double roots[4];
    int nr = math::SolvePolynomial(coeffs, lo, hi, roots);
    int n = 0;
    for (int i = 0; i < nr; ++i) {
        double t = (roots[i] + s0) / dlen;
        if (!(t > tMin && t < tMax)) continue;
        glm::dvec3 p = o + roots[i] * d;
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        glm::dvec3 ring = rho > 0 ? glm::dvec3(p.x, 0, p.z) * (R / rho) : glm::dvec3(R, 0, 0);
        glm::dvec3 nrm = p - ring;
        // POV-Ray's Torus::CalcUV (uv_mapping): u round the y axis, from -x, clockwise seen
        // from +y; v round the tube, from the inside.
        const double u = 1.0 - (std::atan2(p.z, p.x) + M_PI) / (2 * M_PI);
        const double v = (std::atan2(p.y, rho - R) + M_PI) / (2 * M_PI);
        PushHit(out, n, maxHits, t, nrm, {u, v});
    }
    return n;
}

bool TorusShape::Inside(const glm::dvec3& p) const {
    double R = std::abs(major_), r = std::abs(minor_);
    double rho = std::sqrt(p.x * p.x + p.z * p.z) - R;
    return rho * rho + p.y * p.y < r * r;
}

}  // namespace nsc::shapes
