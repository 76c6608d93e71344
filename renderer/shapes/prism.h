// POV-Ray's prism: a closed 2-D spline in the x-z plane swept along y, straight or conic.
//
// Design note. The pieces are profile_spline.h's cubics (x(u), z(u)), built from the points
// where the evaluator says each piece starts; a Bezier piece runs from its last control point
// to its first, as POV-Ray stores it, so that normals and inside agree with POV-Ray's. A ray
// meets a piece of the linear sweep where the 2-D line of its shadow in x-z crosses the curve
// (one polynomial of the piece's degree in u), of the conic sweep where the plane through the
// ray and the apex does; math::SolvePolynomial isolates the roots in [0, 1] (POV-Ray's `sturm`
// has nothing left to do). The caps are the cross-section at the two heights (for the conic
// sweep scaled by the height), and the cross-section is POV-Ray's even-odd rule: a point is in
// it when a ray towards +x crosses the curves an odd number of times. Normals are POV-Ray's:
// (z'(u), 0, -x'(u)) on the side (out of the solid for a clockwise curve in x-z seen from +y),
// +y on both caps.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/profile_spline.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// The pieces of a prism's curve, in order (empty when it draws nothing).
std::vector<SplineSegment> PrismSegments(const scene::Prism& s);

class PrismShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Prism& s);
    PrismShape(const scene::Prism& s, std::vector<SplineSegment> segments);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;
    /// The even-odd rule in the cross-section (at height 1 for the conic sweep).
    bool InCurve(double x, double z) const;

  private:
    template <class Visit>
    void Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const;

    std::vector<SplineSegment> segments_;
    int degree_;
    bool conic_, open_;
    double height1_, height2_;
    glm::dvec2 curveMin_{0}, curveMax_{0};  ///< the curve's rectangle in x-z
    glm::dvec3 boundsMin_{0}, boundsMax_{0};
};

}  // namespace nsc::shapes
