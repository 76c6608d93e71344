// POV-Ray's disc: a flat ring in the plane through its centre perpendicular to its normal.
//
// Design note. As POV-Ray: a ray meets it where it crosses the plane (none when it runs within
// 1e-10 of parallel to it), at a distance from the centre between the hole's radius and the
// outer radius, both included; the normal is the disc's on both sides; the disc's inside is the
// half-space behind its normal (so that it can bound CSG like a plane); no uv.
#pragma once

#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class DiscShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Disc& s);
    explicit DiscShape(const scene::Disc& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    glm::dvec3 center_, normal_;
    double outer2_, inner2_;  ///< squared radii
};

}  // namespace nsc::shapes
