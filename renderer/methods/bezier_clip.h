// Bézier clipping (Nishita, Sederberg, Kakimoto 1990) of a ray against one rational Bézier piece.
//
// Design note. The piece is projected onto the ray's two planes (RayPlanes), leaving a 2D
// polynomial net whose roots are the hits. Each step bounds the u-roots by the convex hull of the
// control points' signed distances from a line through the origin parallel to the net's
// v-direction (and likewise for v), cuts the net to that interval by de Casteljau, and halves the
// box when a cut removes less than 20 %. Robustness (after Efremov, Havran, Seidel 2005): every
// cut is widened by a small fraction so round-off cannot clip a root away, degenerate directions
// (poles, collapsed edges) fall back to the coordinate axes, the work per ray is bounded, and a
// final Newton polish on the whole piece brings each root to full precision. Stopping tests are
// Euclidean (G divided by the weights), not in G or parameter units alone: with weights of
// 1e-3..1e3 either can be small while the box is still far from the ray. It finds all roots.
#pragma once

#include "renderer/methods/ray_planes.h"
#include "renderer/nurbs/bezier.h"

namespace nsc::render {

struct ClipOptions {
    /// Stop when a box is narrower than this in both local parameters (piece-local, [0,1]), or
    /// when its extent in space is below this fraction of the piece's distance scale. A box
    /// whose centre the final polish cannot bring onto the ray is clipped on, 1000x finer.
    double paramTolerance = 1e-7;
    /// Upper bound on clip steps per piece (a grazing ray subdivides a lot; never loops forever).
    int maxSteps = 4000;
};

/// \brief Per-call limits of one clip (secondary rays; see start_root.h).
struct ClipQuery {
    /// A piece-local box proved to hold no root the caller wants (the root a secondary ray
    /// starts on): clip boxes inside it are dropped. Empty while exS0 > exS1.
    double exS0 = 1, exS1 = 0, exR0 = 1, exR1 = 0;
    /// Any-hit: stop at the first root with t in (tMin, tMax).
    bool stopAtFirst = false;
    double tMin = 0, tMax = HUGE_VAL;
};

/// \brief One root: surface parameters, ray parameter, distance from the ray (|F|).
struct ClipRoot {
    double u = 0, v = 0, t = 0, distance = 0;
};

struct ClipStats {
    int steps = 0, roots = 0;
    bool exhausted = false;  ///< maxSteps reached
    int startProved = 0;     ///< pieces where the caller proved the start root away (ClipQuery)
};

/// Keeps the part [a, b] (0 <= a < b <= 1) of a 2D control polygon (points `stride` apart),
/// exactly by de Casteljau: the right part at a (in place, the last point of each level), then
/// the left part of that at (b-a)/(1-a). kDegree > 0 fixes the degree at compile time (the
/// loops unroll); 0 takes `degreeRun`. Used by the kernel and by ProveStartRoot (start_root.h).
template <int kDegree>
[[gnu::always_inline]] inline void Restrict(glm::dvec2* p, int degreeRun, int stride, double a,
                                            double b) {
    const int degree = kDegree > 0 ? kDegree : degreeRun;
    glm::dvec2 q[kDegree > 0 ? kDegree + 1 : nurbs::kMaxOrder];
    for (int i = 0; i <= degree; ++i) q[i] = p[i * stride];
    if (a > 0) {
        for (int k = 1; k <= degree; ++k)
            for (int i = 0; i <= degree - k; ++i) q[i] = (1 - a) * q[i] + a * q[i + 1];
    }
    if (b < 1) {
        const double t = a > 0 ? (b - a) / (1 - a) : b;
        for (int k = 1; k <= degree; ++k)
            for (int i = degree; i >= k; --i) q[i] = (1 - t) * q[i - 1] + t * q[i];
    }
    for (int i = 0; i <= degree; ++i) p[i * stride] = q[i];
}

/// Calls emit(const ClipRoot&) for every root of the ray on the piece (duplicates from adjacent
/// boxes are merged). projected is the piece's net projected on planes (ProjectNet).
template <typename Emit>
void ClipPiece(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
               const RayPlanes& planes, const ClipOptions& options, ClipStats* stats, Emit&& emit);

/// Non-template core: writes up to maxRoots roots; returns the number found.
int ClipPieceRoots(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
                   const RayPlanes& planes, const ClipOptions& options, ClipRoot* roots,
                   int maxRoots, ClipStats* stats, const ClipQuery* query = nullptr);

template <typename Emit>
void ClipPiece(const nurbs::BezierPatch& piece, const glm::dvec2* projected,
               const RayPlanes& planes, const ClipOptions& options, ClipStats* stats, Emit&& emit) {
    ClipRoot roots[32];
    const int n = ClipPieceRoots(piece, projected, planes, options, roots, 32, stats);
    for (int k = 0; k < n; ++k) emit(roots[k]);
}

/// Range [lo, hi] of x in [0,1] where the convex hull of the points (i/n, d), d in
/// [dmin_i, dmax_i], i = 0..n, meets d = 0 (the clip interval of one direction); false when it
/// does not meet it.
bool HullZeroRange(const double* dmin, const double* dmax, int n, double* lo, double* hi);

/// Newton–Cramer on a projected net from local (s, r); true when |G| fell below tolerance
/// (in the net's units, or, given weightNet, the piece's weights as (w, 0) in the same layout,
/// below tolerance × W(s, r): a Euclidean distance) with (s, r) inside [-slack, 1+slack]^2.
/// Updates s, r; *iterations += n.
bool NewtonOnNet(const glm::dvec2* net, int degU, int degV, double* s, double* r, double tolerance,
                 int maxIterations, double slack, int* iterations,
                 const glm::dvec2* weightNet = nullptr);

}  // namespace nsc::render
