// Constructive solid geometry with POV-Ray's semantics.
//
// Design note. Like POV-Ray, CSG works on the crossings of its children: it collects every
// crossing of every child along the ray and keeps those that its rule allows, judged by the
// inside-ness of the other children at the crossing point:
//   union         keeps all crossings (inner surfaces stay, unlike merge);
//   merge         keeps a crossing of child i when no other child contains the point;
//   intersection  keeps it when every other child contains the point;
//   difference    is the intersection of the first child with the complements of the rest.
// Complemented children (difference) and `inverse` flip the normals, which keeps them pointing
// out of the resulting solid.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/primitive.h"

namespace nsc::shapes {

class CsgPrimitive : public Primitive {
  public:
    using Op = scene::Csg::Op;
    CsgPrimitive(Op op, std::vector<std::unique_ptr<Primitive>> children, bool inverse);

    Bounds3 WorldBounds() const override { return bounds_; }
    Bounds3 SolidBounds() const override { return solidBounds_; }
    bool Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const override;
    void IntersectAll(const Ray& ray, double tMin, double tMax,
                      std::vector<SurfaceHit>& hits) const override;
    bool Inside(const glm::dvec3& worldPoint) const override;
    bool InsideComplement(const glm::dvec3& worldPoint) const override;
    size_t ChildCount() const { return children_.size(); }

  private:
    bool ChildInside(size_t i, const glm::dvec3& p) const;  // with complement for difference
    bool InsideAs(const glm::dvec3& p, bool complement) const;
    bool Keep(size_t child, const glm::dvec3& p) const;

    Op op_;
    std::vector<std::unique_ptr<Primitive>> children_;
    bool inverse_;
    Bounds3 bounds_;       // where kept crossings can be
    Bounds3 solidBounds_;  // where Inside() can be true
};

}  // namespace nsc::shapes
