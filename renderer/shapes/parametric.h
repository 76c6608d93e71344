// POV-Ray's parametric: the surface (x(u, v), y(u, v), z(u, v)) over a (u, v) rectangle, met
// by splitting the rectangle where the functions' bounds allow the ray through.
#pragma once

#include <memory>
#include <vector>

#include "renderer/function/vm.h"
#include "renderer/scene/description.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class ParametricShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Parametric& s);
    explicit ParametricShape(const scene::Parametric& s);
    Bounds3 ObjectBounds() const override;
    /// The nearest crossing only, as POV-Ray finds it.
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    /// A parametric is a surface: nothing is inside it (POV-Ray's rule).
    bool Inside(const glm::dvec3&) const override { return false; }
    /// Function `axis` at (u, v).
    double Value(int axis, const glm::dvec2& uv) const;
    /// The point of the surface at (u, v).
    glm::dvec3 Point(const glm::dvec2& uv) const;

  private:
    /// Lower and upper bounds of function `axis` on the rectangle [lo, hi] (POV-Ray's
    /// Evaluate_Function_Interval_UV: from the corners, as if the function changed at
    /// max_gradient everywhere).
    void Bounds(int axis, const glm::dvec2& lo, const glm::dvec2& hi, double& low,
                double& high) const;
    void Precompute(int sector, const glm::dvec2& lo, const glm::dvec2& hi);
    glm::dvec3 Normal(const glm::dvec2& uv) const;

    scene::Parametric s_;
    function::Context context_;
    /// precompute: the bounds of each function over sector k of the split (1: the whole
    /// rectangle, 2k and 2k + 1 its halves), for k below 2^depth; empty for a function not
    /// precomputed.
    std::vector<double> low_[3], high_[3];
    int precomputed_ = 0;  ///< 2^depth, or 0
};

}  // namespace nsc::shapes
