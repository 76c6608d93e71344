// `clip`: Bézier clipping over each surface's Bézier pieces, the accuracy reference.
//
// Design note. Build() prepares one PieceSet (pieces, grid, BVH over hull boxes) per distinct
// surface; instances share it, since it lives in object space. Intersect() moves the ray into
// object space (t is unchanged by an affine map), walks the BVH front to back and clips every
// piece whose box the ray meets before the nearest root found so far. Because clipping finds all
// roots, the nearest one in (tMin, tMax) is right even on folds and at grazing angles; the price
// is speed, so the seed map uses it only as a fallback. A tight paramTolerance makes it the
// reference; the final Newton polish gives full precision at any tolerance.
#pragma once

#include <memory>
#include <unordered_map>
#include <vector>

#include "renderer/methods/bezier_clip.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/piece_set.h"

namespace nsc::render {

class ClipMethod final : public NurbsMethod {
  public:
    explicit ClipMethod(ClipOptions options = {}) : options_(options) {}
    const char* Name() const override { return "clip"; }
    void Build(std::span<const NurbsInstance> instances) override;
    bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                   NurbsHit* hit, MethodCounters& counters) const override;

    /// Every root with t in (tMin, tMax), sorted by t (tests, `nsc probe`).
    std::vector<ClipRoot> AllRoots(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                                   double tMax) const;
    /// The prepared pieces of a surface given to Build, or null.
    const PieceSet* Pieces(const nurbs::Surface* surface) const;
    const ClipOptions& Options() const { return options_; }

  private:
    template <typename F>
    bool Walk(const NurbsInstance& instance, const WorldRay& ray, double tMin, double* tMax,
              ClipStats* stats, F&& onRoot) const;

    ClipOptions options_;
    std::unordered_map<const nurbs::Surface*, std::unique_ptr<PieceSet>> sets_;
};

/// Ray in an instance's object space (the parameter t is the same as in the world).
inline void ToObjectSpace(const NurbsInstance& instance, const WorldRay& ray, glm::dvec3* o,
                          glm::dvec3* d) {
    const glm::dmat4& m = instance.objectFromWorld;
    *o = glm::dvec3(m * glm::dvec4(ray.origin, 1.0));
    *d = glm::dvec3(m * glm::dvec4(ray.direction, 0.0));
}

}  // namespace nsc::render
