// An independent reference for ray–NURBS intersection: every root along a ray, found by
// adaptive subdivision in long double (the stability suite's random rational cases).
//
// Design note. The suite's ordinary reference (accuracy.h) is clip at a tight tolerance, which
// cannot judge clip itself, nor the seed map that falls back to it. This one shares no code
// path with any method under test: it takes the surfaces' rational Bézier pieces (the kernel's
// A5.7 decomposition, checked against an independent Cox–de Boor evaluation in the unit test)
// into long double, and for each ray
//   1. writes every piece's homogeneous control points as four numbers per point: their signed
//      distances (times w) from two planes that meet in the ray, the ray parameter times w, and
//      w. A zero of both distances is a root; since w > 0, a box whose control distances all
//      have one strict sign holds none (convex hull), nor one whose control t all lie <= tMin;
//   2. halves the surviving boxes by de Casteljau at the midpoint of their longer side (exact
//      splits, no clipping) down to parameter boxes of 2^-14 of the piece;
//   3. there runs Newton in long double on the two distance polynomials from the box centre,
//      and takes the root only if it converges inside that box; otherwise halves on, down to
//      boxes below 1e-9 of the piece, whose centre (Newton-polished when Newton converges) is
//      taken as the root;
//   4. merges the roots found twice (shared piece edges) and sorts them by t.
// Tolerance: a root lies on the ray within 1e-12 of the surface's hull diagonal (Newton's
// acceptance, in long double) and, where the ray crosses the surface at an angle, its (u, v)
// within about 1e-12 of the piece; roots found only by subdivision to 1e-9 boxes (grazing
// rays, double roots) are accurate to the box. Two roots closer than 2^-14 of a piece in (u, v)
// (a ray within about 1e-8 of tangency) may be reported as one. A ray whose subdivision exceeds
// a budget of boxes is reported `unresolved` and excluded from comparisons.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::accuracy {

struct ReferenceRoot {
    double t = 0;  ///< along the world ray (its direction as given)
    int objectIndex = -1;
    glm::dvec2 uv{0};
    glm::dvec3 point{0};             ///< world space
    bool bySubdivisionOnly = false;  ///< Newton did not converge in the final box
};

struct ReferenceRay {
    std::vector<ReferenceRoot> roots;  ///< every root with t > tMin, nearest first
    bool unresolved = false;           ///< the box budget ran out: do not judge this ray
    long boxes = 0;                    ///< boxes examined (cost)
};

/// Cox–de Boor evaluation of a scene patch in long double, independent of renderer/nurbs: the
/// Euclidean point at (u, v) in object space (u, v clamped into the knots' domain).
glm::dvec3 DeBoorPoint(const scene::NurbsPatch& patch, double u, double v);

class SubdivisionReference {
  public:
    /// The NURBS surfaces of the scene: top-level patches and those inside CSG (by their
    /// top-level object's index). Invalid patches are skipped, as the renderer skips them.
    explicit SubdivisionReference(const scene::Description& scene);
    ~SubdivisionReference();
    SubdivisionReference(const SubdivisionReference&) = delete;
    SubdivisionReference& operator=(const SubdivisionReference&) = delete;

    /// Every root of the ray origin + t·direction with tMin < t < tMax.
    ReferenceRay Trace(const glm::dvec3& origin, const glm::dvec3& direction, double tMin,
                       double tMax = INFINITY) const;

    /// World point of an object's surface at (u, v) by DeBoorPoint; nullopt when the object has
    /// no surface. For objects of several surfaces, the one whose point is nearest `near`.
    std::optional<glm::dvec3> PointAt(int objectIndex, glm::dvec2 uv, const glm::dvec3& near) const;

    /// Diagonal of the world box around every control point (accuracy::NurbsDiagonal's).
    double Diagonal() const { return diagonal_; }
    int SurfaceCount() const;
    int PieceCount() const;

    struct Data;

  private:
    std::unique_ptr<Data> data_;
    double diagonal_ = 0;
};

/// The reference for every pixel centre's camera ray, row 0 at the top; `threads` workers
/// (0: hardware threads). Deterministic: each ray is traced alone.
std::vector<ReferenceRay> TraceCameraRays(const SubdivisionReference& reference,
                                          const scene::Camera& camera, int width, int height,
                                          int threads);

}  // namespace nsc::accuracy
