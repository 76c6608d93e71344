// POV-Ray's lathe: a 2-D spline in the (r, y) plane turned about the y axis.
//
// Design note. Every spline type becomes cubic segments r(u), y(u) (u in [0, 1]), as POV-Ray
// stores them. A ray P + k d meets a segment where y(u) = Py + k dy and r(u)^2 = |Pxz + k dxz|^2;
// eliminating k gives one polynomial in u of twice the segment's degree (6 for cubic and
// Bezier splines), whose roots in [0, 1] math::SolvePolynomial isolates (POV-Ray needs its
// `sturm` option for that; nsc accepts and ignores it). Horizontal rays (the polynomial is a
// square) and rays parallel to the axis (its roots are double ones on the axis) are solved
// from the one cubic they reduce to. Normals are POV-Ray's: (y' x, -r' r, y' z), out of the
// solid when the curve turns counter-clockwise in the (r, y) plane; trace() reports the same.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/profile_spline.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// One piece of the profile (x the radius r, y the height), with its bounding annulus.
using LatheSegment = SplineSegment;

/// The segments of a lathe's spline (empty when it has too few points).
std::vector<LatheSegment> LatheSegments(const scene::Lathe& s);

class LatheShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Lathe& s);
    LatheShape(std::vector<LatheSegment> segments, int degree);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    template <class Visit>
    void Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const;
    LocalHit MakeHit(const Ray& ray, double t, int segment, double u) const;

    std::vector<LatheSegment> segments_;
    int degree_;     ///< of the segments' polynomials: 1, 2 or 3
    double radius_;  ///< POV-Ray's Radius2: the largest r of any segment's bound
    double rMin_;    ///< POV-Ray's Radius1: the smallest r of any segment's bound
    double rAbs_;    ///< the largest |r| (the surface turns |r| about the axis)
    double yMin_, yMax_;
};

}  // namespace nsc::shapes
