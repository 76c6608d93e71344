// POV-Ray's superellipsoid { <e, n> }: a rounded box, cylinder, octahedron or star.
//
// Design note. POV-Ray's value is g(g(|x|, |y|, 2/e), |z|, 2/n) - 1 with g(a, b, p) =
// (a^p + b^p)^(1/p): positively homogeneous of degree one, so along a ray it behaves like a
// distance, and smooth inside each of the pieces the planes x = 0, y = 0, z = 0, x = +-y,
// x = +-z, y = +-z cut the box into (there the order and signs of the coordinates are fixed).
// The ray is clipped to the box [-1.01, 1.01]^3 and split at those planes, as POV-Ray does;
// each piece is then sampled more finely, every sign change is bracketed and closed by a
// safeguarded secant (bisection when the secant stalls) to full precision, and a piece whose
// ends are outside but whose slope turns from falling to rising is searched for its least
// value, so a ray grazing the surface finds both crossings where POV-Ray's single Newton try
// may find none. Normals are the gradient of the value (POV-Ray's formula up to scale).
#pragma once

#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class SuperellipsoidShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Superellipsoid& s);
    SuperellipsoidShape(double e, double n);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;

    /// POV-Ray's value at p: negative inside, 0 on the surface.
    double Value(const glm::dvec3& p) const;
    /// Its gradient (an outward normal, not unit) at p.
    glm::dvec3 Gradient(const glm::dvec3& p) const;

  private:
    double ew_, ns_;  ///< POV-Ray's Power[X] = 2 / e and Power[Z] = 2 / n
};

}  // namespace nsc::shapes
