// POV-Ray's surface of revolution: r^2 a piecewise cubic of the height, turned about y.
//
// Design note. Each piece is POV-Ray's: the cubic r^2(y) = A y^3 + B y^2 + C y + D through
// (y1, r1^2) and (y2, r2^2) of points i+1 and i+2, with the slopes of r^2 there taken from the
// neighbours (2 r1 (r2 - r0) / (y2 - y0), 2 r2 (r3 - r1) / (y3 - y1)), coefficients below 1e-10
// set to zero as POV-Ray does. A ray p + k d meets a piece where |pxz + k dxz|^2 = r^2(py + k dy),
// one cubic in k, whose roots math::SolvePolynomial isolates on the part of the ray inside the
// piece's bounding cylinder (POV-Ray's `sturm` has nothing left to do); a root counts when its
// height is within the piece's. The caps are discs at the lowest and highest height (unless
// `open`, and only when their r^2 exceeds 1e-4, as POV-Ray's). Normals (x, -r^2'(y) / 2, z)
// point out of the solid, -y and +y on the caps; uv and the inside test are POV-Ray's.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// One piece: r^2 = ((a y + b) y + c) y + d for y in [y1, y2], with its radii's range.
struct SorSegment {
    double a = 0, b = 0, c = 0, d = 0;
    double y1 = 0, y2 = 0, rMin = 0, rMax = 0;
    double RadiusSquared(double y) const { return ((a * y + b) * y + c) * y + d; }
};

/// The pieces of a sor's points (points.size() - 3 of them).
std::vector<SorSegment> SorSegments(const scene::Sor& s);

class SorShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Sor& s);
    SorShape(std::vector<SorSegment> segments, bool open);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;

  private:
    enum class Part { Base, Cap, Curve };
    template <class Visit>
    void Crossings(const Ray& ray, double tMin, double tMax, Visit&& visit) const;
    LocalHit MakeHit(const Ray& ray, double t, Part part, int segment) const;

    std::vector<SorSegment> segments_;
    bool open_;
    double radius_ = 0;  ///< the largest radius
    double height1_ = 0, height2_ = 0;
    double base2_ = 0, cap2_ = 0;  ///< the caps' squared radii
};

}  // namespace nsc::shapes
