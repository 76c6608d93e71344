// POV-Ray's cone and cylinder (a cylinder is a cone with equal radii), capped unless open.
#pragma once

#include <cmath>
#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// A truncated cone from base (radius r0) to cap (radius r1); a cylinder when r0 == r1.
/// `open` drops the end discs (the solid keeps them for inside tests, as in POV-Ray).
class ConeShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Cone& s);
    static std::unique_ptr<Shape> Create(const scene::Cylinder& s);
    ConeShape(const glm::dvec3& base, double baseRadius, const glm::dvec3& cap, double capRadius,
              bool open);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    glm::dvec3 base_, axis_;  // axis_: unit, from base to cap
    glm::dvec3 ex_, ey_;      // across the axis
    double length_, r0_, r1_;
    bool open_;
    bool valid_;
};

}  // namespace nsc::shapes
