// `seedmap`: camera rays from a rasterised seed map, refined by Newton–Cramer (method.md §1-2).
//
// Design note. BuildForCamera() tessellates every NURBS instance in view (kernel Tessellate, at a
// chordal tolerance of `seedTolerancePixels` at the instance's nearest depth) and rasterises it
// with OSMesa (SeedRasterizer): per pixel the nearest instance and its (u, v, depth). A camera
// ray then runs Newton–Cramer on the two-plane system G_k = N_k·(X,Y,Z) + d_k·W from its pixel's
// seed, on the Bézier piece holding the seed (PieceSet). Beyond the paper it survives its
// failure modes:
// - pixels whose 3x3 neighbourhood holds other ids (silhouettes, borders between surfaces, seed
//   holes) try one seed per distinct id from the nearest pixel holding it and keep the nearest
//   converged hit;
// - a step that leaves the piece hands over to the piece holding the new (u, v); leaving the
//   render range clamps once to its edge, then gives up on that seed;
// - a singular Jacobian (poles, collapsed edges, grazing) is perturbed towards the piece centre;
// - whatever still fails falls back to `clip` on that instance (method SeedMapFallbackClip);
// - a converged root clearly deeper than its seed is checked by clip for a nearer root on the
//   same instance (folds seen edge-on, the far side of objects of about a pixel);
// - instances the map cannot be trusted on (smaller than a few pixels, or tessellated farther
//   than a few pixels from the surface) are asked by clip in every pixel of their screen box;
// - a pixel left without a hit after a seed's Newton ran off its instance's edge asks clip
//   about the instances whose boxes hold that edge point (the next patch of the object);
// - a root in a hole of a trimmed surface is no hit: the map leaves out triangles wholly in
//   holes, but one across a trim edge can still seed a root in a hole, and what lies behind is
//   then not in the map: clip answers the ray on every instance it meets.
// Acceptance: |F| = |G|/W below min(footprintFraction × pixel footprint at the seed's depth,
// relativeTolerance × the NURBS bounding-box diagonal), (u, v) in the render range, t in range.
// Secondary rays (Intersect) have no seed: they go to clip directly. Without OpenGL (or for an
// image beyond its size limit) every camera ray goes to clip, and Warning() says so.
//
// Counters: seedmap.rays, seedmap.seeds (Newton starts), seedmap.iterations, seedmap.hits,
// seedmap.handovers (piece changes), seedmap.clamps (range edge), seedmap.perturbations,
// seedmap.neighbour_seeds (starts from a neighbour pixel), seedmap.failures (starts that did not
// converge), seedmap.fallbacks (rays sent to clip), seedmap.fallback_hits, seedmap.nomap,
// seedmap.silhouette_misses (seedless pixels beside a silhouette whose neighbour seeds failed:
// reported as misses unless fallbackWithoutOwnSeed), seedmap.verifications (clip asked for a
// nearer root), seedmap.border_checks (clip asked about the instances at the edge a seedless
// pixel's Newton ran off), seedmap.checks (clip asked about a tiny or untrusted instance; how many
// instances are so marked is BuildStats().checkedInstances).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/methods/seedmap/seed_map_checks.h"
#include "renderer/methods/seedmap/seed_rasterizer.h"

namespace nsc::render {

struct SeedMapOptions {
    double seedTolerancePixels = 1.0;  ///< chordal error of the seed tessellation, in pixels
    int maxPerSpan = 48;               ///< tessellation cap, segments per knot span
    int maxIterations = 10;
    double footprintFraction = 1e-5;  ///< of the pixel footprint at the hit's depth
    /// of the NURBS instances' world bounding-box diagonal. 1e-9, not just below issue 5's 1e-6
    /// bound: Newton converges quadratically, so the last factor of 100 costs at most one step,
    /// and at 1e-7 a few hits in ten thousand still missed 1e-6 (docs/evaluation.md, the
    /// tolerance sweep: same camera cost, every hit within 1e-6 at 1e-9).
    double relativeTolerance = 1e-9;
    bool fallback = true;  ///< send what Newton cannot solve to clip
    /// Also for pixels without a seed of their own whose neighbours' seeds failed (rays just
    /// outside a tessellated silhouette, nearly all misses): exact at silhouettes, but slow.
    bool fallbackWithoutOwnSeed = false;
    /// A converged root deeper than its seed by more than this many pixel footprints may be a
    /// farther fold or the far side of a thin object (the nearer sheet can lie within any fixed
    /// depth fraction): clip on that instance, limited to nearer roots, confirms it. Any depth
    /// at all: at half a footprint a low-resolution map's seed on a lip lay between a fold's
    /// two roots, and Newton took the farther (docs/stability.md).
    double verifyDepthPixels = 0.0;
    /// Instances whose projected box is smaller than this in both directions can fall between
    /// the rasteriser's samples, and closed ones (tubes, spheres) thinner than this have their
    /// near and far sides within a seed's error: pixels inside the box also ask clip about them.
    double tinyPixels = 4.0;
    /// At a silhouette, border or depth jump (the careful path) a root met at a grazing angle,
    /// |cos| between ray and normal below this, is confirmed by clip as well.
    double grazingCos = 0.3;
    /// Instances whose seed tessellation stays farther than this from the surface (the
    /// per-span cap reached, uneven rational parametrisations) give seeds that cannot be
    /// trusted, not even as to which surface is nearest: pixels inside their box ask clip too.
    double untrustedPixels = 2.0;
    /// Instances whose projected box is smaller than this in both directions (at most
    /// tinyPixels: clip answers in every pixel of such a box) are drawn with one grid cell per
    /// knot span, the fewest triangles: their seeds only start Newton, so a finer grid there
    /// costs vertices (the raster's cost) and buys nothing (docs/methods.md, "What the seed map
    /// draws").
    double coarsePixels = 4.0;
    /// Leave out the knot spans that cannot reach the image (SpanInView); false for tests
    /// comparing with the whole surface's map.
    bool cullSpans = true;
    ClipOptions clip{};
    /// Count into per-thread integer fields, added to the map only in FlushCounters().
    bool batchCounters = false;
};

/// \brief Figures of the last BuildForCamera, for --stats and tests.
struct SeedMapBuildStats {
    double loadSeconds = 0, contextSeconds = 0, tessellateSeconds = 0, rasterSeconds = 0,
           totalSeconds = 0;
    std::size_t instancesInView = 0, triangles = 0, vertices = 0;
    std::size_t checkedInstances = 0;  ///< tiny or untrusted instances clip also answers for
    std::size_t heldPixels =
        0;  ///< pixels the map holds (the rectangle the visible boxes project to)
    std::size_t coarseInstances = 0;  ///< drawn with one cell per span (coarsePixels)
    std::size_t culledSpans = 0;      ///< knot spans of visible instances left out: out of view
    bool haveMap = false;
};

class SeedMapMethod final : public CameraNurbsMethod {
  public:
    explicit SeedMapMethod(SeedMapOptions options = {});
    ~SeedMapMethod() override;
    const char* Name() const override { return "seedmap"; }
    void Build(std::span<const NurbsInstance> instances) override;
    bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                   NurbsHit* hit, MethodCounters& counters) const override;
    /// Secondary rays are clip's (ClipMethod::IntersectSecondary).
    bool IntersectSecondary(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                            double tMax, const glm::dvec2* startUv, bool anyHit, NurbsHit* hit,
                            MethodCounters& counters) const override;
    void BuildForCamera(const scene::Camera& camera, int width, int height) override;
    bool IntersectCamera(double x, double y, const WorldRay& ray, double tMin, double tMax,
                         int* instanceIndex, NurbsHit* hit,
                         MethodCounters& counters) const override;
    void ReportTimings(std::map<std::string, double>& timings) const override;
    std::string Warning() const override { return warning_; }
    void FlushCounters(MethodCounters& counters) const override;

    const SeedMap& Map() const { return map_; }
    const SeedMapBuildStats& BuildStats() const { return buildStats_; }
    const ClipMethod& Clip() const { return clip_; }

    /// Newton–Cramer from one seed on instance k (index into the built instances); public for
    /// tests and `nsc probe`. trace, when given, receives (u, v, |F|) per iteration; detail,
    /// when given, what the checks after Newton need (NewtonDetail).
    struct Counts {
        std::uint64_t seeds = 0, iterations = 0, handovers = 0, clamps = 0, perturbations = 0,
                      failures = 0, neighbourSeeds = 0, silhouetteMisses = 0, verifications = 0,
                      checks = 0, borderChecks = 0, fallbacks = 0, fallbackHits = 0;
    };
    /// What a Newton run learnt beyond its hit, for the caller's checks.
    struct NewtonDetail {
        bool wantCosine = false;  ///< in: compute `cosine` (a second net projection per root)
        bool flipped = false;     ///< the root faces the ray the other way than the seed did
        double cosine = 1;        ///< |cos| between the ray and the normal at the root, if wanted
        bool leftDomain = false;  ///< gave up leaving the instance's domain, at edgeUv
        /// converged to a root in a hole of a trimmed surface (no hit: the ray may go on to a
        /// farther root of it or to a surface behind, which the map does not show here)
        bool trimmed = false;
        glm::dvec2 edgeUv{0};
    };
    bool NewtonFromSeed(int k, const WorldRay& ray, double u0, double v0, double seedDepth,
                        double tMin, double tMax, NurbsHit* hit, Counts* counts,
                        std::vector<glm::dvec3>* trace = nullptr,
                        NewtonDetail* detail = nullptr) const;

  private:
    struct InstanceData {
        NurbsInstance instance;
        const PieceSet* pieces = nullptr;
        nurbs::Bounds3 worldBounds;
        nurbs::Bounds3 hitBounds;  ///< worldBounds widened for rounding: the clip calls' cull
    };
    bool ClipAll(const WorldRay& ray, double tMin, double tMax, int* instanceIndex, NurbsHit* hit,
                 MethodCounters& counters) const;
    double Tolerance(double depth) const;
    void Record(const Counts& c, MethodCounters& counters) const;
    bool DepthSuspect(const WorldRay& ray, const NurbsHit& hit, double seedDepth) const;
    double FootprintDepth(double depth) const;
    bool DeeperThanSeed(const WorldRay& ray, const NurbsHit& hit, double seedDepth) const;
    /// The instances other than k whose boxes hold the point of instance k at uv.
    template <typename F>
    void ForEachBorderNeighbour(int k, glm::dvec2 uv, F&& f) const;
    void ClassifyPixels();
    int ReportIndex(int k) const;

    struct CameraRay;  // IntersectCamera's phases, for one ray

    // BuildForCamera's phases.
    /// An instance in view: its depth range and, when wholly in front, its screen box.
    struct Visible {
        int k;
        double zMin, zMax;
        bool boxed;
        double x0, y0, x1, y1;
    };
    /// An instance clip answers for in a pixel box (x0, y0, x1, y1).
    using CheckedBox = std::pair<int, std::array<int, 4>>;
    std::vector<Visible> FindVisible(int width, int height) const;
    void DepthRange(const std::vector<Visible>& visible, double* zNear, double* zFar) const;
    /// tess: scratch storage, reused from one instance to the next.
    void AddToSeedMesh(const Visible& vis, double zNear, double zFar, int width, int height,
                       SeedMesh& mesh, std::vector<CheckedBox>& checked, nurbs::Tessellation& tess,
                       std::vector<std::uint32_t>& remap);
    /// Whether the knot span (iu, iv) of instance k can reach the image: false when its piece's
    /// control box lies wholly behind the camera or beyond one side of the view (with FindVisible's
    /// margin), where every triangle of it would be clipped away.
    bool SpanInView(int k, int iu, int iv, int width, int height) const;
    bool EnsureRasterizer(std::string* error);
    static PixelRect MapRect(const std::vector<Visible>& visible, int width, int height);
    void FinishMap(const std::vector<CheckedBox>& checked, int width, int height);

    SeedMapOptions options_;
    ClipMethod clip_;
    std::vector<InstanceData> instances_;
    /// Per instance, the others whose (widened) boxes overlap its box: ForEachBorderNeighbour's
    /// candidates.
    std::vector<std::vector<int>> touching_;
    void BuildTouching();
    double sceneDiagonal_ = 1;
    std::unique_ptr<SeedRasterizer> rasterizer_;
    bool rasterizerFailed_ = false;
    CameraProjection projection_;
    int width_ = 0, height_ = 0;
    double pixelAngle_ = 0;  ///< footprint per unit depth (perspective) or per pixel (ortho)
    double depthUnit_ = 1;   ///< |camera direction|: the map's depths are in this unit
    SeedMap map_;
    std::vector<std::uint8_t>
        uniform_;  ///< per held pixel (map_.Index): 3x3 neighbourhood of one id and depth
    PixelInstanceLists checks_;  ///< per pixel, the tiny or untrusted instances clip answers for
    SeedMapBuildStats buildStats_;
    std::string warning_;
};

}  // namespace nsc::render
