// NURBS intersection methods behind one interface.
//
// Design note. A method is chosen by name (scene::NurbsMethod, `--nurbs-method`), never by a
// magic number. Every method intersects world-space rays with NURBS instances for secondary
// rays; a camera method (the seed map) additionally answers camera rays by pixel. All methods
// use the one geometry kernel in renderer/nurbs/; none keeps a private evaluator.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::nurbs {
class Surface;  // renderer/nurbs/surface.h
}

namespace nsc::render {

/// \brief A NURBS surface placed in the world.
struct NurbsInstance {
    const nurbs::Surface* surface = nullptr;  ///< in object space
    glm::dmat4 worldFromObject{1.0}, objectFromWorld{1.0};
    int objectIndex = -1;  ///< top-level object index, as `nsc dump` reports it
    int instanceIndex = -1;
};

/// \brief Which method produced a hit (the AOV `method` channel): the scene::NurbsMethod's
/// value (1 seedmap, 2 clip, ...), None (0) for a hit on no NURBS, plus kFellBack when the
/// camera method handed the ray to the method named by the rest.
enum class MethodId : std::uint8_t { None = 0 };
inline constexpr std::uint8_t kFellBack = 0x80;

constexpr MethodId IdOf(scene::NurbsMethod kind) {
    return static_cast<MethodId>(static_cast<std::uint8_t>(kind));
}
/// The seed map gave up on a ray and clip answered it (130).
inline constexpr MethodId kSeedMapFellBackToClip =
    static_cast<MethodId>(kFellBack | static_cast<std::uint8_t>(scene::NurbsMethod::Clip));

/// "seedmap", ..., "none", or "seedmap, fell back to clip" (for probe and reports).
std::string NameOf(MethodId id);

struct NurbsHit {
    double t = 0;        ///< world-ray parameter
    glm::dvec2 uv{0};    ///< surface parameters
    int iterations = 0;  ///< Newton iterations (or subdivision steps) spent
    MethodId method = MethodId::None;
};

/// \brief Counters a method increments; merged over threads for --stats.
using MethodCounters = std::map<std::string, std::uint64_t>;

/// \brief A ray in the world: origin, direction (not necessarily unit).
struct WorldRay {
    glm::dvec3 origin{0}, direction{0, 0, 1};
};

class NurbsMethod {
  public:
    virtual ~NurbsMethod() = default;
    virtual const char* Name() const = 0;
    /// Preprocess the instances this method will serve (BVH, refinement, ...). Called once.
    virtual void Build(std::span<const NurbsInstance> instances) = 0;
    /// Nearest hit on one instance with t in (tMin, tMax). Thread-safe after Build.
    virtual bool Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                           double tMax, NurbsHit* hit, MethodCounters& counters) const = 0;
    /// Secondary-ray form of Intersect. `startUv`, when not null, are the surface parameters
    /// of the point on this instance the ray leaves (the previous hit; the origin is moved off
    /// the surface by less than the hit's error bound, so the ray has a root there just behind
    /// tMin): a method may prove that root away instead of resolving it. With `anyHit` any
    /// crossing in (tMin, tMax) is an answer, not only the nearest (shadow rays). The answer
    /// is the same set of roots either way; the default is Intersect.
    virtual bool IntersectSecondary(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                                    double tMax, const glm::dvec2* startUv, bool anyHit,
                                    NurbsHit* hit, MethodCounters& counters) const {
        (void)startUv, (void)anyHit;
        return Intersect(instance, ray, tMin, tMax, hit, counters);
    }
    /// Adds named timings of its preprocessing in seconds (e.g. "seedmap.build"), for --stats.
    virtual void ReportTimings(std::map<std::string, double>& timings) const {}
    /// A message for the user when the method runs degraded (e.g. no OpenGL: the seed map falls
    /// back to clip for every camera ray); empty otherwise.
    virtual std::string Warning() const { return {}; }
    /// Adds counts a method holds back for speed into `counters`. Methods that count per ray
    /// into fixed integer fields (MethodParameters::batchCounters) add them to the map only here;
    /// a caller that enables batching calls this on each worker thread, with that thread's
    /// counters, at the end of every tile (and before the thread ends). Without batching it does
    /// nothing and every Intersect adds its counts before returning.
    virtual void FlushCounters(MethodCounters& counters) const {}

  protected:
    /// A key for this object's batched counters that no other method object ever had (a
    /// pointer can be reused by the next object and inherit a thread's unflushed counts).
    std::uint64_t CounterKey() const { return counterKey_; }

  private:
    static std::uint64_t NextCounterKey();
    std::uint64_t counterKey_ = NextCounterKey();
};

/// \brief A method that serves camera rays by pixel, from state built per camera.
class CameraNurbsMethod : public NurbsMethod {
  public:
    /// Build the per-camera state for an image of width x height.
    virtual void BuildForCamera(const scene::Camera& camera, int width, int height) = 0;
    /// Nearest NURBS hit of the camera ray through image position (x, y) in pixels
    /// (continuous coordinates, (0,0) the top-left corner of the image).
    virtual bool IntersectCamera(double x, double y, const WorldRay& ray, double tMin, double tMax,
                                 int* instanceIndex, NurbsHit* hit,
                                 MethodCounters& counters) const = 0;
};

/// \brief The accuracy / density parameters of the methods, for `nsc bench` sweeps. The defaults
/// are what CreateNurbsMethod(kind, forCameraRays) uses.
struct MethodParameters {
    /// martin: the flatness constant C of Martin et al.'s knot count per span,
    /// n = C·max|A_j|·Δt^{3/2}/sqrt(mean|V_j|) (larger C: more, flatter pieces, better starts).
    double martinFlatness = 1.0;
    int martinMaxKnotsPerSpan = 64;  ///< cap on the knots the criterion inserts into one span
    int martinMaxIterations = 7;     ///< MAXITER
    /// martin: hit when |F| < this × the surface's hull-box diagonal (object space).
    double martinTolerance = 1e-7;
    /// mesh: segments per knot span in u and v (N×N quads per Bézier piece) ...
    int meshSegmentsPerSpan = 8;
    /// ... or, when > 0, as many as the chordal tolerance needs (this × the surface's hull-box
    /// diagonal), capped at meshMaxSegmentsPerSpan.
    double meshChordalTolerance = 0;
    int meshMaxSegmentsPerSpan = 256;
    /// seedmap: chordal error of the seed-map tessellation in pixels at each instance's nearest
    /// depth (the factor on projected size that sets segments per span; smaller: denser) ...
    double seedmapTolerancePixels = 1.0;
    int seedmapMaxPerSpan = 48;  ///< ... capped at this many segments per knot span
    /// seedmap: Newton accepts |F| below this × the NURBS bounding-box diagonal (and below
    /// seedmapFootprintFraction × the pixel footprint at the hit's depth) ...
    double seedmapRelativeTolerance = 1e-9;
    double seedmapFootprintFraction = 1e-5;
    int seedmapMaxIterations = 10;  ///< ... within this many iterations per seed
    /// clip (and seedmap's clip fallback): stop subdividing when a box is narrower than this in
    /// both piece-local parameters.
    double clipParamTolerance = 1e-7;
    /// Count into fixed per-thread fields and add them to the MethodCounters map only in
    /// FlushCounters (the caller must then call it; see NurbsMethod::FlushCounters).
    bool batchCounters = false;
};

/// Creates a method by kind (Default resolves to the documented default for its role: seedmap
/// for camera rays, clip for secondary rays). Returns null for an unknown kind; the caller
/// reports that to the user. A SeedMap method asked for secondary rays is a seed map whose
/// Intersect() is clip's: there is no seed for a secondary ray. martin and mesh serve both.
/// About how many bytes the method's Build takes per Bézier piece of a surface, at its default
/// parameters: the render's memory budget is checked against it before anything is built.
std::size_t BuildBytesPerPiece(scene::NurbsMethod kind);

std::unique_ptr<NurbsMethod> CreateNurbsMethod(scene::NurbsMethod kind, bool forCameraRays);
std::unique_ptr<NurbsMethod> CreateNurbsMethod(scene::NurbsMethod kind, bool forCameraRays,
                                               const MethodParameters& parameters);

}  // namespace nsc::render
