#include "renderer/shapes/plane.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> PlaneShape::Create(const scene::Plane& s) {
    return std::make_unique<PlaneShape>(s.normal, s.distance);
}

PlaneShape::PlaneShape(const glm::dvec3& normal, double distance) {
    double len = glm::length(normal);
    // POV-Ray normalises the plane normal and scales the distance with it.
    normal_ = len > 0 ? normal / len : glm::dvec3(0, 1, 0);
    distance_ = len > 0 ? distance : 0.0;
}

Bounds3 PlaneShape::ObjectBounds() const {
    return Bounds3(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
}

int PlaneShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double denom = glm::dot(normal_, ray.direction);
    if (denom == 0.0) return 0;
    double t = (distance_ - glm::dot(normal_, ray.origin)) / denom;
    int n = 0;
    if (t > tMin && t < tMax) PushHit(out, n, maxHits, t, normal_);
    return n;
}

bool PlaneShape::Inside(const glm::dvec3& p) const {
    return glm::dot(normal_, p) < distance_;
}

}  // namespace nsc::shapes
