// `martin`: Martin, Cohen, Fish, Shirley 2000, "Practical ray tracing of trimmed NURBS surfaces".
//
// Design note. Build() refines each distinct surface by knot insertion (kernel RefineKnotsU/V)
// with their curvature criterion: a knot span [t_i, t_i+1) of a control row gets
//   n = ceil(C · max_j |A_j| · Δt^{3/2} / sqrt(mean_j |V_j|))
// new, evenly spaced knots, V and A the first and second derivative control points of the row's
// B-spline curve over that span (Euclidean points), n the maximum over all rows (and columns for
// v). The refined surface is decomposed into Bézier pieces (interior knots raised to full
// multiplicity, kernel DecomposeBezier via PieceSet), and a BVH over the pieces' control-hull
// boxes is built by sorting on the largest axis and splitting in half (PieceSet); each leaf holds
// its pieces' (u, v) intervals. A ray visits the leaves its boxes meet, nearest first, and runs
// Newton–Cramer on the two-plane system from the **midpoint of each leaf piece's interval**,
// with their termination rules: hit when |F| < eps; miss when |F| grows, when (u, v) leaves the
// surface's domain, or after MAXITER (7) steps. On a tiny |det J| the estimate is jittered,
// u <- u + 0.1·rand·(u0 - u) (and v alike), rand from a per-ray hash so images do not depend on
// threads. Newton evaluates the exact surface: while (u, v) lies in another piece than the
// current one it continues on that piece's net (the pieces are the surface, not a stand-in).
// Nothing is added to hide the method's weak spots (holes where the root lies outside the leaf
// Newton starts in and no other leaf's start converges, wrong roots at silhouettes, seams and
// poles); the tests and the benchmark measure them.
//
// Counters: martin.rays, martin.starts (leaf Newton starts), martin.iterations, martin.hits,
// martin.converged (starts that met |F| < eps in (tMin, tMax)), martin.grew, martin.left_domain,
// martin.maxiter, martin.jitters.
#pragma once

#include <memory>
#include <unordered_map>

#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/piece_set.h"

namespace nsc::render {

struct MartinOptions {
    double flatness = 1.0;  ///< C
    int maxKnotsPerSpan = 64;
    int maxIterations = 7;    ///< MAXITER
    double tolerance = 1e-7;  ///< eps, × the surface's hull-box diagonal (object space)
    bool batchCounters = false;
};

/// Knots Martin et al.'s criterion inserts into the u (alongU) or v spans of a surface, sorted.
std::vector<double> MartinRefinementKnots(const nurbs::Surface& surface, bool alongU, double C,
                                          int maxPerSpan);

class MartinMethod final : public NurbsMethod {
  public:
    ~MartinMethod() override;
    explicit MartinMethod(MartinOptions options = {}) : options_(options) {}
    const char* Name() const override { return "martin"; }
    void Build(std::span<const NurbsInstance> instances) override;
    bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin, double tMax,
                   NurbsHit* hit, MethodCounters& counters) const override;
    void ReportTimings(std::map<std::string, double>& timings) const override;
    void FlushCounters(MethodCounters& counters) const override;

    /// The refined pieces of a surface given to Build, or null.
    const PieceSet* Pieces(const nurbs::Surface* surface) const;
    const MartinOptions& Options() const { return options_; }

  private:
    struct Prepared {
        std::unique_ptr<nurbs::Surface> refined;
        std::unique_ptr<PieceSet> pieces;
    };
    MartinOptions options_;
    std::unordered_map<const nurbs::Surface*, Prepared> sets_;
    double buildSeconds_ = 0;
};

}  // namespace nsc::render
