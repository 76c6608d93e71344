#include "renderer/shapes/polygon.h"

#include <cmath>

namespace nsc::shapes {

namespace {

constexpr double kParallel = 1e-10;  // POV-Ray's ZERO_TOLERANCE, on the unit direction

}  // namespace

bool InPolygon(const std::vector<glm::dvec2>& points, double u, double v) {
    const std::size_t n = points.size();
    if (n < 3) return false;
    bool inside = false;
    std::size_t first = 0, i0 = 0;
    for (std::size_t i = 1; i < n;) {
        const glm::dvec2 a = points[i0], b = points[i];
        const bool aAbove = a.y >= v, bAbove = b.y >= v;
        // The edge straddles the line v; it crosses the ray towards +u when the point is left
        // of it (a multiplication instead of the division, as Haines writes it).
        if (aAbove != bAbove && (((b.y - v) * (a.x - b.x) >= (b.x - u) * (a.y - b.y)) == bAbove))
            inside = !inside;
        if (i + 2 < n && b == points[first]) {  // closed: the next sub-polygon starts
            first = i + 1;
            i0 = i + 1;
            i += 2;
        } else {
            i0 = i;
            ++i;
        }
    }
    return inside;
}

std::unique_ptr<Shape> PolygonShape::Create(const scene::Polygon& s) {
    return std::make_unique<PolygonShape>(s);
}

PolygonShape::PolygonShape(const scene::Polygon& s)
    : origin_(s.origin),
      axisU_(s.axisU),
      axisV_(s.axisV),
      normal_(glm::cross(s.axisU, s.axisV)),
      points_(s.points) {}

Bounds3 PolygonShape::ObjectBounds() const {
    if (points_.size() < 3) return Bounds3();
    glm::dvec3 lo(math::kInfinity), hi(-math::kInfinity);
    for (const glm::dvec2& p : points_) {
        const glm::dvec3 q = origin_ + p.x * axisU_ + p.y * axisV_;
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    return Bounds3(lo, hi);
}

int PolygonShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0) || points_.size() < 3) return 0;
    const double along = glm::dot(ray.direction, normal_);
    if (std::abs(along) < kParallel * len) return 0;
    const double t = glm::dot(origin_ - ray.origin, normal_) / along;
    if (!(t > tMin && t < tMax)) return 0;
    const glm::dvec3 q = ray.At(t) - origin_;
    int n = 0;
    if (InPolygon(points_, glm::dot(q, axisU_), glm::dot(q, axisV_)))
        PushHit(out, n, maxHits, t, normal_);
    return n;
}

}  // namespace nsc::shapes
