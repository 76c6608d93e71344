// Shadow rays against the subdivision reference (see shadow_compare.h).
#include "renderer/accuracy/shadow_compare.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/surface.h"

namespace nsc::accuracy {

namespace {

/// The shadow ray from a camera ray's nearest root to a light, and its tMin.
bool ShadowRay(const ReferenceRoot& start, const scene::Light& light, double diagonal,
               glm::dvec3* d, double* tMin) {
    *d = light.position - start.point;
    const double length = glm::length(*d);
    if (!(length > 0)) return false;
    *tMin = 1e-5 * diagonal / length;
    return true;
}

}  // namespace

double ShadowComparison::FailureRate() const {
    return double(leaks + falseShadows) / double(std::max(1L, rays));
}

std::vector<signed char> ReferenceShadows(const scene::Description& scene,
                                          const SubdivisionReference& reference,
                                          const std::vector<ReferenceRay>& cameraRays,
                                          int threads) {
    const size_t lights = scene.lights.size();
    std::vector<signed char> out(cameraRays.size() * lights, -1);
    const double diagonal = std::max(reference.Diagonal(), 1e-300);
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i; (i = next++) < cameraRays.size();) {
            const ReferenceRay& camera = cameraRays[i];
            if (camera.unresolved || camera.roots.empty()) continue;
            for (size_t l = 0; l < lights; ++l) {
                glm::dvec3 d;
                double tMin;
                if (!ShadowRay(camera.roots.front(), scene.lights[l], diagonal, &d, &tMin))
                    continue;
                const ReferenceRay r = reference.Trace(camera.roots.front().point, d, tMin, 1.0);
                if (r.unresolved) continue;
                out[i * lights + l] = r.roots.empty() ? 0 : 1;
            }
        }
    };
    const int n = threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int k = 1; k < n; ++k) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
}

ShadowComparison CompareShadowRays(const scene::Description& scene,
                                   const SubdivisionReference& reference,
                                   const std::vector<ReferenceRay>& cameraRays,
                                   const std::vector<signed char>& shadows,
                                   scene::NurbsMethod method) {
    ShadowComparison c;
    std::vector<std::unique_ptr<nurbs::Surface>> surfaces;
    std::vector<render::NurbsInstance> instances;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const auto* patch = std::get_if<scene::NurbsPatch>(&scene.objects[i].shape);
        if (!patch) continue;
        surfaces.push_back(std::make_unique<nurbs::Surface>(*patch));
        render::NurbsInstance in;
        in.surface = surfaces.back().get();
        in.worldFromObject = scene.objects[i].worldFromObject;
        in.objectFromWorld = glm::inverse(in.worldFromObject);
        in.objectIndex = int(i);
        in.instanceIndex = int(instances.size());
        instances.push_back(in);
    }
    std::unique_ptr<render::NurbsMethod> m = render::CreateNurbsMethod(method, false);
    if (!m) return c;
    m->Build(instances);
    render::MethodCounters counters;
    const double diagonal = std::max(reference.Diagonal(), 1e-300);
    const size_t lights = scene.lights.size();
    for (size_t i = 0; i < cameraRays.size(); ++i) {
        for (size_t l = 0; l < lights && i * lights + l < shadows.size(); ++l) {
            const signed char refOccluded = shadows[i * lights + l];
            if (refOccluded < 0) continue;
            const ReferenceRoot& start = cameraRays[i].roots.front();
            glm::dvec3 d;
            double tMin;
            if (!ShadowRay(start, scene.lights[l], diagonal, &d, &tMin)) continue;
            ++c.rays;
            bool occluded = false;
            for (const render::NurbsInstance& in : instances) {
                render::NurbsHit hit;
                const glm::dvec2* startUv =
                    in.objectIndex == start.objectIndex ? &start.uv : nullptr;
                if (m->IntersectSecondary(in, {start.point, d}, tMin, 1.0, startUv, true, &hit,
                                          counters)) {
                    occluded = true;
                    break;
                }
            }
            c.occluded += refOccluded;
            if (refOccluded && !occluded) ++c.leaks;
            if (!refOccluded && occluded) ++c.falseShadows;
        }
    }
    return c;
}

}  // namespace nsc::accuracy
