// POV-Ray's lemon: the spindle of a torus between two parallel discs, from a base point to an
// apex point.
#pragma once

#include <memory>

#include <glm/mat3x3.hpp>

#include "renderer/shapes/shape.h"
#include "renderer/shapes/spindle.h"

namespace nsc::shapes {

/// Solved in a frame of its own: the base at the origin, the apex at (0, 1, 0), lengths divided
/// by the axis length. The spindle's circle (the inner radius) passes through the rims of both
/// discs, its centre on the far side of the axis, as POV-Ray's Compute_Lemon_Data places it;
/// an inner radius too small to reach both rims is raised to the smallest that does.
class LemonShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Lemon& s);
    explicit LemonShape(const scene::Lemon& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
    const Spindle& Body() const { return spindle_; }

    /// The smallest inner radius whose circle meets both rims, for the axis length 1.
    static double SmallestInnerRadius(double baseRadius, double apexRadius);

  private:
    glm::dvec3 ToFrame(const glm::dvec3& p) const { return frameFrom_ * (p - base_) / length_; }

    glm::dvec3 base_;
    double length_ = 1;
    glm::dmat3 frameFrom_{1.0};               ///< rows: the frame's axes (the lemon's axis second)
    double baseRadius_ = 0, apexRadius_ = 0;  ///< in the frame
    bool open_ = false;
    Spindle spindle_;
};

}  // namespace nsc::shapes
