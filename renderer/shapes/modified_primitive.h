// POV-Ray's object modifiers that change what is drawn, for any primitive: clipped_by,
// bounded_by, no_image, no_reflection.
//
// Design note. The modifiers belong to the object, not to its shape, so one wrapper around any
// Primitive (a shape, a CSG tree, a NURBS patch) applies them, as POV-Ray's object code does
// around every shape's intersection routine:
//   clipped_by    a crossing is kept only where the point is inside every clipping object;
//                 the object is inside only there too (POV-Ray's Inside_Object);
//   bounded_by    a ray that misses a bounding object and does not start inside it misses the
//                 object (Ray_In_Bound); whatever the ray meets of the object then counts, also
//                 outside the bound;
//                 (so a bound smaller than the object cuts it at the bound's outline);
//   ray kinds     no_image hides the object from camera rays and the refractions that follow
//                 them, no_reflection from every ray after a reflection.
#pragma once

#include <memory>
#include <vector>

#include "renderer/shapes/primitive.h"

namespace nsc::shapes {

class ModifiedPrimitive : public Primitive {
  public:
    struct Modifiers {
        std::vector<std::unique_ptr<Primitive>> clips;
        std::vector<std::unique_ptr<Primitive>> bounds;
        bool noImage = false;
        bool noReflection = false;
    };
    ModifiedPrimitive(std::unique_ptr<Primitive> inner, Modifiers modifiers);

    Bounds3 WorldBounds() const override { return bounds_; }
    Bounds3 SolidBounds() const override { return solidBounds_; }
    bool Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const override;
    bool IntersectQuery(const Ray& ray, double tMin, double tMax, const RayQuery& query,
                        SurfaceHit* hit) const override;
    void IntersectAll(const Ray& ray, double tMin, double tMax,
                      std::vector<SurfaceHit>& hits) const override;
    bool Inside(const glm::dvec3& worldPoint) const override;
    bool InsideComplement(const glm::dvec3& worldPoint) const override;

    /// Whether rays of this kind see the object at all (no_image, no_reflection).
    bool Visible(RayKind kind) const;
    /// Whether the ray reaches the object: through its box and every bounding object.
    bool Admits(const Ray& ray) const;
    /// Whether a point is inside every clipping object.
    bool InClips(const glm::dvec3& p) const;

  private:
    bool Nearest(const Ray& ray, double tMin, double tMax, const RayQuery* query,
                 SurfaceHit* hit) const;

    std::unique_ptr<Primitive> inner_;
    Modifiers m_;
    Bounds3 bounds_, solidBounds_;
};

/// POV-Ray's measure of a box, by which it decides whether a bound's box replaces an
/// object's: infinite when unbounded in some axis, zero when empty.
double BoxVolume(const Bounds3& b);

}  // namespace nsc::shapes
