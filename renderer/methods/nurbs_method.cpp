#include "renderer/methods/nurbs_method.h"

#include <atomic>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/martin_method.h"
#include "renderer/methods/mesh_method.h"
#include "renderer/methods/seedmap/seedmap_method.h"

namespace nsc::render {

std::uint64_t NurbsMethod::NextCounterKey() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

std::string NameOf(MethodId id) {
    const auto value = static_cast<std::uint8_t>(id);
    if (id == MethodId::None) return "none";
    const auto kind = static_cast<scene::NurbsMethod>(value & ~kFellBack);
    const std::string name = scene::NameOf(kind);
    if (name == "default") return "unknown";
    return value & kFellBack
               ? std::string(scene::NameOf(scene::NurbsMethod::SeedMap)) + ", fell back to " + name
               : name;
}

std::size_t BuildBytesPerPiece(scene::NurbsMethod kind) {
    // Peak resident memory of `nsc render` on one bicubic patch of 297 x 297 and 497 x 497
    // pieces at 64 x 48 (/usr/bin/time %M, less `nsc check` of the same scene), per piece.
    switch (kind) {
        case scene::NurbsMethod::SeedMap:
            return 1700;
        case scene::NurbsMethod::Martin:
            return 4500;
        case scene::NurbsMethod::Mesh:
            return 15000;  // 8 x 8 quads per piece
        default:
            return 1100;  // clip
    }
}

std::unique_ptr<NurbsMethod> CreateNurbsMethod(scene::NurbsMethod kind, bool forCameraRays) {
    return CreateNurbsMethod(kind, forCameraRays, MethodParameters{});
}

std::unique_ptr<NurbsMethod> CreateNurbsMethod(scene::NurbsMethod kind, bool forCameraRays,
                                               const MethodParameters& p) {
    using K = scene::NurbsMethod;
    if (kind == K::Default) kind = forCameraRays ? K::SeedMap : K::Clip;
    switch (kind) {
        case K::SeedMap: {
            SeedMapOptions o;
            o.seedTolerancePixels = p.seedmapTolerancePixels;
            o.maxPerSpan = p.seedmapMaxPerSpan;
            o.relativeTolerance = p.seedmapRelativeTolerance;
            o.footprintFraction = p.seedmapFootprintFraction;
            o.maxIterations = p.seedmapMaxIterations;
            o.clip.paramTolerance = p.clipParamTolerance;
            o.batchCounters = p.batchCounters;
            return std::make_unique<SeedMapMethod>(o);
        }
        case K::Clip: {
            ClipOptions o;
            o.paramTolerance = p.clipParamTolerance;
            return std::make_unique<ClipMethod>(o, p.batchCounters);
        }
        case K::Martin: {
            MartinOptions o;
            o.flatness = p.martinFlatness;
            o.maxKnotsPerSpan = p.martinMaxKnotsPerSpan;
            o.maxIterations = p.martinMaxIterations;
            o.tolerance = p.martinTolerance;
            o.batchCounters = p.batchCounters;
            return std::make_unique<MartinMethod>(o);
        }
        case K::Mesh: {
            MeshOptions o;
            o.segmentsPerSpan = p.meshSegmentsPerSpan;
            o.chordalTolerance = p.meshChordalTolerance;
            o.maxSegmentsPerSpan = p.meshMaxSegmentsPerSpan;
            o.batchCounters = p.batchCounters;
            return std::make_unique<MeshMethod>(o);
        }
        case K::Default:
            break;
    }
    return nullptr;
}

}  // namespace nsc::render
