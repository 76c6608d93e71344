#include "renderer/shapes/ovus.h"

#include <algorithm>
#include <cmath>

#include "renderer/math/roots.h"
#include "renderer/shapes/sphere.h"

namespace nsc::shapes {

std::unique_ptr<Shape> OvusShape::Create(const scene::Ovus& s) {
    if (s.topRadius >= 2 * s.bottomRadius)
        return std::make_unique<SphereShape>(glm::dvec3(0, s.bottomRadius, 0), s.topRadius);
    return std::make_unique<OvusShape>(s.bottomRadius, s.topRadius);
}

OvusShape::OvusShape(double bottom, double top) : bottom_(bottom), top_(top) {
    // POV-Ray's placement: the spindle's circle has twice the larger radius and touches the
    // larger sphere from inside at its band's end on that side; the other end is where the
    // line from the circle's centre through the smaller sphere's centre meets that sphere.
    Spindle& s = spindle_;
    if (bottom > top) {
        s.r = 2 * bottom;
        s.c = 2 * top - bottom - top * top / (2 * bottom);
        s.a = std::sqrt(std::max(0.0, bottom * bottom - s.c * s.c));
        s.y0 = -s.c;
        s.y1 = (bottom - s.c) * top / (s.r - top) + bottom;
    } else {
        s.r = 2 * top;
        s.c = -2 * top + bottom + 1.5 * top * top / bottom;
        s.a = std::sqrt(std::max(0.0, top * top - (s.c - bottom) * (s.c - bottom)));
        s.y1 = 2 * bottom - s.c;
        s.y0 = -s.c * bottom / (s.r - bottom);
    }
}

Bounds3 OvusShape::ObjectBounds() const {
    const double w = std::max({bottom_, top_, spindle_.MaxRadius()});
    return Bounds3(glm::dvec3(-w, -bottom_, -w), glm::dvec3(w, bottom_ + top_, w));
}

int OvusShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0)) return 0;
    const glm::dvec3 d = ray.direction / len;
    const double lo = tMin * len, hi = tMax * len;
    int n = 0;
    // A sphere's crossings on its side of the band (below y0 for the bottom, above y1 for
    // the top one).
    auto sphere = [&](const glm::dvec3& centre, double radius, bool below, double limit) {
        const glm::dvec3 q = ray.origin - centre;
        double s[2];
        const int k = math::SolveQuadratic(1.0, 2 * glm::dot(q, d),
                                           glm::dot(q, q) - radius * radius, &s[0], &s[1]);
        for (int i = 0; i < k; ++i) {
            if (!(s[i] > lo && s[i] < hi)) continue;
            const glm::dvec3 p = ray.origin + s[i] * d;
            if (below ? !(p.y < limit) : !(p.y > limit)) continue;
            PushHit(out, n, maxHits, s[i] / len, (p - centre) / radius);
        }
    };
    sphere(glm::dvec3(0), bottom_, true, spindle_.y0);
    sphere(glm::dvec3(0, bottom_, 0), top_, false, spindle_.y1);
    double s[4];
    glm::dvec3 normals[4];
    const int k = spindle_.Crossings(ray.origin, d, lo, hi, s, normals);
    for (int i = 0; i < k; ++i) PushHit(out, n, maxHits, s[i] / len, normals[i]);
    return n;
}

bool OvusShape::Inside(const glm::dvec3& p) const {
    const glm::dvec3 above = p - glm::dvec3(0, bottom_, 0);
    return glm::dot(p, p) < bottom_ * bottom_ || glm::dot(above, above) < top_ * top_ ||
           spindle_.Inside(p);
}

}  // namespace nsc::shapes
