// POV-Ray's sphere_sweep: the union of the spheres along a spline of centres and radii.
//
// Design note. Between two spheres the linear sweep is their convex hull: two spheres and the
// cone tangent to both, one convex solid, which a line enters once and leaves once (exact:
// quadratics only). The sweep is the union of its pieces, so the surface along a ray is the
// boundary of the union of the pieces' intervals, found over the whole line before (tMin, tMax)
// cuts it: a ray that starts inside sees only where it leaves, and the pieces' surfaces inside
// other pieces never show (POV-Ray removes them by testing each crossing against the other
// segments). A b_spline or cubic_spline segment is a sphere moving along a cubic; it is
// followed by kPiecesPerSegment linear pieces between spheres on the spline, which lie within
// a small fraction of the radius of the true envelope (docs/shapes.md).
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class SphereSweepShape : public Shape {
  public:
    static constexpr int kPiecesPerSegment = 64;
    static std::unique_ptr<Shape> Create(const scene::SphereSweep& s);
    /// The spheres (centre, radius in w) the linear pieces join, in order.
    explicit SphereSweepShape(std::vector<glm::dvec4> spheres);
    Bounds3 ObjectBounds() const override { return bounds_; }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3& p) const override;
    /// The spheres of a spline sweep at its pieces' ends (for linear, the spheres given).
    static std::vector<glm::dvec4> SampleSpline(const scene::SphereSweep& s);

  private:
    struct Piece {
        glm::dvec3 c0, c1;  ///< the sphere centres
        double r0, r1;
        glm::dvec3 axis{0, 1, 0};  ///< unit, c0 to c1
        double length = 0;
        double nx = 0, nr = 1;    ///< the cone's normal in (axial, radial) coordinates
        bool sphereOnly = false;  ///< one sphere holds the other: the larger is the piece
        glm::dvec3 boundCentre{0};
        double boundRadius = 0;
    };
    struct Crossing {
        double t;
        glm::dvec3 n;
    };
    /// The piece's interval along the line o + s d (|d| = 1); false when the line misses it.
    static bool Interval(const Piece& p, const glm::dvec3& o, const glm::dvec3& d, Crossing* in,
                         Crossing* out);
    static bool InsidePiece(const Piece& p, const glm::dvec3& q);
    std::vector<Piece> pieces_;
    Bounds3 bounds_;
};

}  // namespace nsc::shapes
