// POV-Ray's ovus: an egg of two spheres on the y axis joined by the spindle of a torus.
#pragma once

#include <memory>

#include "renderer/shapes/shape.h"
#include "renderer/shapes/spindle.h"

namespace nsc::shapes {

/// The bottom sphere (radius `bottom`) is centred at the origin, the top one (radius `top`) at
/// (0, bottom, 0); between the heights where the spindle touches them the spindle is the
/// surface. POV-Ray's parser places the spindle (its circle twice the larger radius, tangent
/// inside both spheres); with top >= 2 bottom it draws the top sphere alone, as this does.
class OvusShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Ovus& s);
    OvusShape(double bottom, double top);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
    const Spindle& Join() const { return spindle_; }

  private:
    double bottom_, top_;
    Spindle spindle_;  ///< its band: from the bottom sphere's cap to the top sphere's
};

}  // namespace nsc::shapes
