// POV-Ray's torus: a quartic in its own object space.
#pragma once

#include <cmath>
#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// POV-Ray's torus: major radius in the x-z plane around the y axis.
class TorusShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Torus& s);
    TorusShape(double major, double minor) : major_(major), minor_(minor) {}
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    double major_, minor_;
};

}  // namespace nsc::shapes
