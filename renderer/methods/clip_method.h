// `clip`: Bézier clipping over each surface's Bézier pieces, the accuracy reference.
//
// Design note. Build() prepares one PieceSet (pieces, grid, BVH over hull boxes) per distinct
// surface; instances share it, since it lives in object space. Intersect() moves the ray into
// object space (t is unchanged by an affine map), walks the BVH front to back and clips every
// piece whose box the ray meets before the nearest root found so far. Because clipping finds all
// roots, the nearest one in (tMin, tMax) is right even on folds and at grazing angles; the price
// is speed, so the seed map uses it only as a fallback. A tight paramTolerance makes it the
// reference; the final Newton polish gives full precision at any tolerance.
//
// Clipping walks sub-pieces (each Bézier piece cut into up to 4 x 4, exactly): a smaller piece
// is flatter, so its hull rejects a passing ray sooner and the BVH culls the parts of a surface
// a ray's segment does not reach (a secondary ray's other crossings behind its origin), and the
// proof that a secondary ray's start root is alone (start_root.h) succeeds on a whole
// sub-piece more often. On POV-Ray's teapot with shadows, 4 x 4 took the integrator from 597M
// to 480M instructions without the proof and 634M to 400M with it (callgrind, 256²).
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
    ~ClipMethod() override;
    /// batchCounters: see MethodParameters::batchCounters (FlushCounters per tile).
    explicit ClipMethod(ClipOptions options = {}, bool batchCounters = false)
        : options_(options), batchCounters_(batchCounters) {}
    const char* Name() const override { return "clip"; }
    void Build(std::span<const NurbsInstance> instances) override;
    bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                   NurbsHit* hit, MethodCounters& counters) const override;
    /// Proves the start root away (start_root.h) on the piece holding startUv, and stops at
    /// the first root in range for anyHit.
    bool IntersectSecondary(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                            double tMax, const glm::dvec2* startUv, bool anyHit, NurbsHit* hit,
                            MethodCounters& counters) const override;
    void FlushCounters(MethodCounters& counters) const override;

    /// Every root with t in (tMin, tMax), sorted by t (tests, `nsc probe`).
    std::vector<ClipRoot> AllRoots(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                                   double tMax) const;
    /// The prepared pieces of a surface given to Build, or null.
    const PieceSet* Pieces(const nurbs::Surface* surface) const;
    const ClipOptions& Options() const { return options_; }
    /// Sub-pieces per Bézier piece and direction in the sets clipping walks (1: none).
    int Split() const { return split_; }
    /// Upper bound on the sub-pieces Build() makes over all surfaces (memory: ~0.6 kB each).
    static constexpr std::size_t kSubPieceBudget = 16384;

  private:
    // Clips the pieces the ray reaches; onRoot(root) returns false to stop (any-hit).
    template <typename F>
    bool Walk(const NurbsInstance& instance, const WorldRay& ray, double tMin, double* tMax,
              const glm::dvec2* startUv, bool anyHit, ClipStats* stats, F&& onRoot) const;
    bool Answer(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                const glm::dvec2* startUv, bool anyHit, NurbsHit* hit,
                MethodCounters& counters) const;

    ClipOptions options_;
    bool batchCounters_ = false;
    // Per surface: its Bézier pieces (Pieces(), the seed map's Newton) and the set clipping
    // walks, the same pieces cut into split x split sub-pieces (Build() says why and how many).
    std::unordered_map<const nurbs::Surface*, std::unique_ptr<PieceSet>> sets_, splitSets_;
    std::unordered_map<const nurbs::Surface*, const PieceSet*> clipSets_;
    // clipSets_ by NurbsInstance::instanceIndex, with the surface to confirm it: every shadow
    // ray asks per instance, and a pointer hash costs a division (ClipSetOf).
    std::vector<std::pair<const nurbs::Surface*, const PieceSet*>> clipSetByIndex_;
    const PieceSet* ClipSetOf(const NurbsInstance& instance) const;
    int split_ = 1;
};

/// Ray in an instance's object space (the parameter t is the same as in the world).
inline void ToObjectSpace(const NurbsInstance& instance, const WorldRay& ray, glm::dvec3* o,
                          glm::dvec3* d) {
    const glm::dmat4& m = instance.objectFromWorld;
    *o = glm::dvec3(m * glm::dvec4(ray.origin, 1.0));
    *d = glm::dvec3(m * glm::dvec4(ray.direction, 0.0));
}

}  // namespace nsc::render
