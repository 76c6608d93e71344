// POV-Ray's polygon: flat sub-polygons in one plane, filled by the even-odd rule.
//
// Design note. The evaluator puts the points in the plane's own axes (POV-Ray's frame: the
// first point, the first point apart from it, the first after that off their line). A ray
// meets the polygon where it crosses the plane (none within 1e-10 of parallel, POV-Ray's
// ZERO_TOLERANCE) at a point inside: Haines's crossings test towards +u over every edge, which
// jumps from one sub-polygon to the next where a point repeats its sub-polygon's first point,
// as POV-Ray's in_polygon does. The normal is the plane's on both sides; a polygon holds no
// volume, so Inside is false everywhere (POV-Ray's polygon is not solid in CSG).
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// POV-Ray's even-odd test of (u, v) against closed sub-polygons given one after another.
bool InPolygon(const std::vector<glm::dvec2>& points, double u, double v);

class PolygonShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Polygon& s);
    explicit PolygonShape(const scene::Polygon& s);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3&) const override { return false; }

  private:
    glm::dvec3 origin_, axisU_, axisV_, normal_;
    std::vector<glm::dvec2> points_;
};

}  // namespace nsc::shapes
