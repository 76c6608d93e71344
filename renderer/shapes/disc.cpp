#include "renderer/shapes/disc.h"

#include <cmath>

namespace nsc::shapes {

namespace {

constexpr double kParallel = 1e-10;  // POV-Ray's EPSILON, on the unit direction
constexpr double kThickness = 1e-3;  // POV-Ray's SMALL_TOLERANCE: the box's half-thickness

}  // namespace

std::unique_ptr<Shape> DiscShape::Create(const scene::Disc& s) {
    return std::make_unique<DiscShape>(s);
}

DiscShape::DiscShape(const scene::Disc& s)
    : center_(s.center),
      normal_(glm::length(s.normal) > 0 ? glm::normalize(s.normal) : glm::dvec3(0, 0, 1)),
      outer2_(s.radius * s.radius),
      inner2_(s.holeRadius * s.holeRadius) {}

Bounds3 DiscShape::ObjectBounds() const {
    // The ring's extent along each axis, and the plane's thin slab.
    const double r = std::sqrt(outer2_);
    glm::dvec3 half;
    for (int i = 0; i < 3; ++i)
        half[i] = r * std::sqrt(std::max(0.0, 1 - normal_[i] * normal_[i])) +
                  kThickness * std::abs(normal_[i]);
    return Bounds3(center_ - half, center_ + half);
}

int DiscShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    const double len = glm::length(ray.direction);
    if (!(len > 0)) return 0;
    const double along = glm::dot(ray.direction, normal_);
    if (std::abs(along) <= kParallel * len) return 0;
    const double t = glm::dot(center_ - ray.origin, normal_) / along;
    const glm::dvec3 q = ray.At(t) - center_;
    const glm::dvec3 inPlane = q - glm::dot(q, normal_) * normal_;
    const double r2 = glm::dot(inPlane, inPlane);
    int n = 0;
    if (r2 >= inner2_ && r2 <= outer2_ && t > tMin && t < tMax)
        PushHit(out, n, maxHits, t, normal_);
    return n;
}

bool DiscShape::Inside(const glm::dvec3& p) const {
    return glm::dot(p - center_, normal_) < 0;
}

}  // namespace nsc::shapes
