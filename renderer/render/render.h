// The renderer's public interface: a scene description in, pixels out.
//
// Design note. The executable calls Render() once per frame. Everything the renderer builds
// (primitives, the top-level BVH, NURBS method state such as a seed map) lives inside one call
// and is built only for what the scene uses. The image is the same for any thread count:
// pixels are independent and every per-pixel random choice is seeded by the pixel.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/methods/newton_trace.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/render/antialias.h"
#include "renderer/scene/description.h"

namespace nsc::render {

/// \brief What the camera ray through one pixel centre hits, in double precision (for
/// accuracy measurement: `nsc bench`, tests/stability/). objectIndex -1: a miss.
struct PixelHit {
    double t = 0;
    glm::dvec3 point{0}, shadingNormal{0};
    int objectIndex = -1;  ///< as `nsc dump` reports it
    glm::dvec2 uv{0};
    int iterations = 0;
    MethodId method = MethodId::None;
};

struct MethodParameters;  // renderer/methods/nurbs_method.h

/// \brief A rectangle of pixels, end exclusive: x0 <= x < x1, y0 <= y < y1.
struct ImageRegion {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct Options {
    int width = 800, height = 600;
    int threads = 0;          ///< 0: all hardware threads
    int samplesPerPixel = 1;  ///< stratified, deterministic
    /// POV-Ray's adaptive anti-aliasing (renderer/render/antialias.h); when enabled it takes
    /// the place of samplesPerPixel.
    AntialiasOptions antialias;
    /// Stratified samples per pixel the renderer takes: samplesPerPixel, or 1 (the first pass)
    /// under anti-aliasing.
    int StratifiedSamples() const { return antialias.Enabled() ? 1 : std::max(1, samplesPerPixel); }
    /// Override the scene's settings when not Default.
    scene::NurbsMethod cameraMethod = scene::NurbsMethod::Default;
    scene::NurbsMethod secondaryMethod = scene::NurbsMethod::Default;
    bool wantAovs = false;  ///< fill Image::aovs
    /// When set, only these pixels of the width x height frame are traced (a farm's tile), and
    /// the Image holds only them (its memory follows the part, not the frame). The camera and
    /// every sample are the whole frame's, so the pixels equal the whole render's bit for bit.
    std::optional<ImageRegion> region;
    /// When set, filled with width*height PixelHits (row 0 at the top) for pixel centres: the
    /// whole frame's, also with a region (those outside it stay empty).
    std::vector<PixelHit>* pixelHits = nullptr;
    /// When set, the accuracy / density parameters of the methods (`nsc bench` sweeps);
    /// otherwise each method's defaults.
    const MethodParameters* methodParameters = nullptr;
    /// Called from the rendering threads, serialised, with the fraction done in [0, 1].
    std::function<void(double)> progress;
    /// Resident memory the render may bring the process to (0: no budget): checked before the
    /// NURBS methods build their data, which can be far larger than the scene.
    std::int64_t maxMemoryBytes = 0;
};

/// \brief The inspection channels (AOVs) of a render with Options::wantAovs, in this order:
/// the centre ray's distance, hit point, shading normal, object index (-1: a miss), surface
/// parameters, iterations, and which NURBS method answered (MethodId).
enum class Aov : int { Z, PX, PY, PZ, NX, NY, NZ, ObjectId, U, V, Iterations, Method, Count };
/// The channels' names in files (EXR), by Aov.
inline constexpr const char* kAovNames[] = {
    "Z", "P.X", "P.Y", "P.Z", "N.X", "N.Y", "N.Z", "objectid", "u", "v", "iterations", "method"};
static_assert(std::size(kAovNames) == static_cast<std::size_t>(Aov::Count));

/// \brief A rendered frame, or the part of it Options::region asked for: linear RGBA, row 0
/// at the top; optional named float channels.
struct Image {
    int width = 0, height = 0;
    /// Where pixel (0, 0) lies in the frame: the region's upper-left corner, else (0, 0).
    int originX = 0, originY = 0;
    std::vector<float> rgba;  ///< width*height*4
    /// AOV channels (name, values), width*height each, in Aov order.
    std::vector<std::pair<std::string, std::vector<float>>> aovs;
    /// One AOV channel (the image must have them: Options::wantAovs).
    const std::vector<float>& Channel(Aov aov) const {
        return aovs.at(static_cast<std::size_t>(aov)).second;
    }
};

/// \brief Counters and timings for --stats.
struct Stats {
    /// Primitives, BVH, method preprocessing (seed map, ...). With more than one thread the seed
    /// map's build runs beside the first tiles: it is in both figures, and
    /// timings["render.overlapped_build"] says how long.
    double buildSeconds = 0;
    double renderSeconds = 0;
    std::uint64_t cameraRays = 0, shadowRays = 0, reflectionRays = 0, refractionRays = 0;
    std::map<std::string, double> timings;          ///< further named phases, seconds
    std::map<std::string, std::uint64_t> counters;  ///< e.g. "seedmap.fallbacks"
    std::vector<std::string> warnings;              ///< for the user, e.g. a missing seed map
    /// The camera-ray NURBS method, and for `auto` why ("clip (auto: ...)"); empty without
    /// camera-ray NURBS.
    std::string cameraMethod;
};

/// Thrown for conditions the scene description allows but the renderer cannot serve
/// (for example an OpenGL context that cannot be created). Message is for the user.
struct RenderError {
    std::string message;
    /// The scene asks for more than the memory budget: an error of the scene (at `source`),
    /// not of the renderer.
    bool overBudget = false;
    scene::SourceRef source{};
};

Image Render(const scene::Description& scene, const Options& options, Stats* stats = nullptr);

/// \brief What one camera ray hits (`nsc probe`): every AOV field, the shaded colour, and the
/// method counters this one ray incremented (seeds, iterations, hand-overs, fallbacks, ...).
struct ProbeResult {
    bool hit = false;
    double t = 0;                                               ///< ray distance (the Z AOV)
    glm::dvec3 point{0}, geometricNormal{0}, shadingNormal{0};  ///< world space, unit normals
    int objectIndex = -1;                                       ///< as `nsc dump` reports it
    glm::dvec2 uv{0};
    int iterations = 0;
    MethodId method = MethodId::None;
    std::string cameraMethod;               ///< as Stats::cameraMethod
    double r = 0, g = 0, b = 0, alpha = 0;  ///< linear colour of the pixel sample
    std::map<std::string, std::uint64_t> counters;
    /// What the NURBS methods did for the camera ray, in order: seeds, Newton iterations,
    /// hand-overs, perturbations, fallbacks, clip roots (renderer/methods/newton_trace.h).
    NewtonTrace trace;
};

/// Traces the camera ray through image position (x, y) in pixels ((x + 0.5, y + 0.5) is the
/// centre of pixel (x, y)) of an options.width x options.height image. Builds the same state
/// as Render(), so the answer is the one Render() would give for that sample.
ProbeResult Probe(const scene::Description& scene, const Options& options, double x, double y);

}  // namespace nsc::render
