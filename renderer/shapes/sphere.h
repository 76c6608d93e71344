// POV-Ray's sphere in its own object space: both crossings, outward normals, inside-ness.
#pragma once

#include <cmath>
#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class SphereShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Sphere& s);
    SphereShape(const glm::dvec3& center, double radius)
        : center_(center), radius_(std::abs(radius)) {}
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
    /// POV-Ray's (u, v) of a sphere at a point relative to its centre (uv_mapping).
    static glm::dvec2 SphereUv(const glm::dvec3& fromCentre);

  private:
    glm::dvec3 center_;
    double radius_;
};

}  // namespace nsc::shapes
