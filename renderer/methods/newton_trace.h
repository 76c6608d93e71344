// What the NURBS methods did for one ray, step by step: the Newton trace of `nsc probe`.
//
// Design note. A render traces millions of rays and wants none of this; a probe traces one and
// wants all of it. So the sink is a thread_local pointer that only Probe() sets (TraceScope,
// around the one camera-ray query on its own thread). A method reads it once per call
// (ActiveTrace()) and appends only when it is set: the cost of not probing is one thread-local
// load and a null test per ray, plus an untaken branch per Newton iteration. Events are plain
// data in the order they happened; the CLI formats them (renderer/cli/probe_command.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace nsc::render {

enum class TraceKind : std::uint8_t {
    /// seedmap: a seed read from the map. pixelX/pixelY: whose pixel, neighbour: not the ray's
    /// own pixel; object; (u, v) as rasterised; t: the seed's camera depth.
    Seed,
    /// A Newton start (seedmap: from the seed; martin: a leaf's centre). object, piece, (u, v)
    /// where it starts (clamped into the domain), tolerance: the acceptance bound on |F|.
    Start,
    /// One Newton–Cramer step: (u, v) before it, f: F on the two ray planes (G/W with W bounded
    /// below by the piece's least weight, as the methods test it), residual |f|, det of the
    /// Jacobian, step (du, dv) taken.
    Iteration,
    /// A singular Jacobian: instead of a Newton step, a step towards the piece centre (seedmap)
    /// or a random jitter (martin). Fields as for Iteration.
    Perturbation,
    /// The step left its Bézier piece: Newton continues on piece `piece` at (u, v).
    Handover,
    /// The step left the surface's range: (u, v) clamped to its edge (seedmap, once per start).
    Clamp,
    /// A start ended: end (why), (u, v), residual and, when converged, t (world ray parameter).
    End,
    /// seedmap: a converged root rejected as deeper than the seed (another root behind a fold).
    Rejected,
    /// seedmap: a converged root at (u, v), t in a hole of its trimmed surface: no hit.
    Trimmed,
    /// seedmap: clip called on `object` because Newton could not answer.
    Fallback,
    /// seedmap: the pixel has no seed of its own and its neighbours' seeds failed: reported as
    /// a miss at a silhouette (no clip; SeedMapOptions::fallbackWithoutOwnSeed).
    SilhouetteMiss,
    /// seedmap: no seed map (no OpenGL): clip on every instance.
    NoMap,
    /// clip: one root on `object`: (u, v), t, residual (distance from the ray).
    ClipRoot,
    /// clip: one instance done: count = clipping / subdivision steps, roots = roots found,
    /// exhausted = the step limit was reached.
    ClipSummary,
};

enum class TraceEnd : std::uint8_t {
    None,
    Converged,      ///< |F| below tolerance, t in range: a hit
    OutOfRange,     ///< converged, but t outside the query's range (or behind a nearer hit)
    LeftDomain,     ///< the step left the surface (after the one clamp) or found no piece
    MaxIterations,  ///< the iteration limit was reached
    Diverging,      ///< |F| grew (martin: once; seedmap: three times)
    Singular,       ///< the Jacobian stayed singular after the perturbations, or a step was NaN
    BadStart,       ///< no piece holds the seed, or the ray or seed is degenerate
};

struct TraceEvent {
    TraceKind kind = TraceKind::Start;
    TraceEnd end = TraceEnd::None;
    bool neighbour = false;
    bool exhausted = false;
    int object = -1;  ///< top-level object index, as `nsc dump` reports it
    int piece = -1;   ///< Bézier piece index within the surface's PieceSet
    int pixelX = -1, pixelY = -1;
    double u = 0, v = 0;
    glm::dvec2 f{0};
    double residual = 0, tolerance = 0, det = 0;
    glm::dvec2 step{0};
    double t = 0;
    int count = 0, roots = 0;
};

struct NewtonTrace {
    std::vector<TraceEvent> events;
    TraceEvent& Add(TraceKind kind) {
        events.emplace_back();
        events.back().kind = kind;
        return events.back();
    }
};

inline thread_local NewtonTrace* tActiveTrace = nullptr;

/// The trace of the ray this thread is tracing, or null (always, outside Probe()).
inline NewtonTrace* ActiveTrace() {
    return tActiveTrace;
}

/// Sets this thread's trace for its lifetime.
class TraceScope {
  public:
    explicit TraceScope(NewtonTrace* trace) : previous_(tActiveTrace) { tActiveTrace = trace; }
    ~TraceScope() { tActiveTrace = previous_; }
    TraceScope(const TraceScope&) = delete;
    TraceScope& operator=(const TraceScope&) = delete;

  private:
    NewtonTrace* previous_;
};

}  // namespace nsc::render
