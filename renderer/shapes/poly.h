// POV-Ray's poly (and its cubic and quartic forms): the surface where a polynomial in x, y
// and z of degree 2 to 7 is zero, unbounded like the quadric.
#pragma once

#include <memory>
#include <vector>

#include "renderer/math/polynomial_roots.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class PolyShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Poly& s);
    explicit PolyShape(const scene::Poly& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    /// POV-Ray's rule: inside where the polynomial is below 1e-4.
    bool Inside(const glm::dvec3& p) const override;
    /// The polynomial's value at p.
    double Value(const glm::dvec3& p) const;
    /// Its gradient at p: the outward normal, not normalised.
    glm::dvec3 Gradient(const glm::dvec3& p) const;

  private:
    struct Term {
        int i, j, k;  // the powers of x, y and z
        double c;
    };
    int order_;
    std::vector<Term> terms_;  // the non-zero ones
    math::RootMethod method_;
};

}  // namespace nsc::shapes
