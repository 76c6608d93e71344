// POV-Ray's isosurface: where a user function of x, y, z crosses its threshold, inside its
// container (a box or a sphere), found along each ray by POV-Ray's interval subdivision.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "renderer/function/vm.h"
#include "renderer/scene/description.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class IsosurfaceShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Isosurface& s);
    explicit IsosurfaceShape(const scene::Isosurface& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    /// Inside the container where the function is not above the threshold (POV-Ray's rule).
    bool Inside(const glm::dvec3& p) const override;
    /// The function's value at p minus the threshold: negative inside.
    double Value(const glm::dvec3& p) const;
    /// The steepest change of the function per unit the root search has met so far (POV-Ray
    /// compares it with max_gradient after the render).
    double FoundGradient() const { return foundGradient_.load(std::memory_order_relaxed); }
    /// POV-Ray's message when the gradient found and max_gradient differ enough to matter
    /// (holes, or a slower render than needed); empty otherwise, and with `evaluate`.
    std::string GradientWarning() const;
    std::string AfterRenderWarning() const override { return GradientWarning(); }

  private:
    struct Walk;
    bool FindRoot(Walk& w, double t1, double t2, double& root) const;
    glm::dvec3 Gradient(const glm::dvec3& p) const;

    scene::Isosurface s_;
    function::Context context_;
    /// Shared by every thread that renders: the maximum is the same in any order.
    mutable std::atomic<double> foundGradient_{0.0};
};

}  // namespace nsc::shapes
