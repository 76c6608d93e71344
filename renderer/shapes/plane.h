// POV-Ray's plane: unbounded, with a solid half-space for CSG.
#pragma once

#include <cmath>
#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// normal·p = distance; the inside is where normal·p < distance (POV-Ray's convention).
class PlaneShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Plane& s);
    PlaneShape(const glm::dvec3& normal, double distance);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    glm::dvec3 normal_;
    double distance_;
};

}  // namespace nsc::shapes
