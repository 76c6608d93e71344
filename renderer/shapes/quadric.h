// POV-Ray's quadric: the second-degree surface
//   A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0,
// unbounded like a plane, with its inside where the polynomial is <= 0 (as POV-Ray's).
#pragma once

#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class QuadricShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Quadric& s);
    explicit QuadricShape(const scene::Quadric& q);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
    /// The polynomial's value at p (negative inside).
    double Value(const glm::dvec3& p) const;
    /// Its gradient at p: the outward normal, not normalised.
    glm::dvec3 Gradient(const glm::dvec3& p) const;

  private:
    // x^T Q x + 2 l.x + j with Q symmetric: Q's diagonal is (A, B, C) and its off-diagonal
    // entries half of D, E, F; l is half of (G, H, I).
    glm::dmat3 q_;
    glm::dvec3 l_;
    double j_;
};

}  // namespace nsc::shapes
