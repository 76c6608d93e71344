#include "renderer/methods/nurbs_method.h"

#include <atomic>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/martin_method.h"
#include "renderer/methods/mesh_method.h"
#include "renderer/methods/seedmap_method.h"

namespace nsc::render {

std::uint64_t NurbsMethod::NextCounterKey() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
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
        case K::Default: break;
    }
    return nullptr;
}

}  // namespace nsc::render
