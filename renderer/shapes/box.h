// POV-Ray's axis-aligned box in its own object space (slab test).
#pragma once

#include <cmath>
#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class BoxShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Box& s);
    BoxShape(const glm::dvec3& a, const glm::dvec3& b) : box_(a, b) {}
    Bounds3 ObjectBounds() const override { return box_; }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    /// POV-Ray's (u, v) of the box at a point of the face across `axis` on side `sign`.
    glm::dvec2 FaceUv(const glm::dvec3& point, int axis, double sign) const;
    Bounds3 box_;
};

}  // namespace nsc::shapes
