#include "renderer/render/light_sampling.h"

#include <exception>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"
#include "renderer/math/rng.h"

namespace nsc::render {

std::vector<std::unique_ptr<SceneGeometry>> BuildProjectedThrough(const scene::Description& scene) {
    std::vector<std::unique_ptr<SceneGeometry>> out;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const scene::Light& light = scene.lights[i];
        if (!light.projectedThrough) continue;
        out.resize(scene.lights.size());
        // The object alone, as a scene of its own: its rays are only asked where they meet it.
        scene::Description alone;
        alone.settings = scene.settings;
        alone.camera = scene.camera;
        alone.objects.push_back(*light.projectedThrough);
        auto geometry = std::make_unique<SceneGeometry>();
        std::map<std::string, std::uint64_t> counters;
        try {
            geometry->Build(alone, scene::NurbsMethod::Clip, scene::NurbsMethod::Clip, 1, 1,
                            counters);
        } catch (const std::exception&) {
            continue;  // no geometry: the light reaches nothing
        }
        out[i] = std::move(geometry);
    }
    return out;
}

Rgb SampledLight(const scene::Finish& finish, const LitSurface& at, const scene::Light& light,
                 std::size_t index, const Rgb& color) {
    const scene::AreaLight& area = *light.area;
    glm::dvec3 axis1, axis2;
    lights::GridAxes(light, at.p, axis1, axis2);
    // Its own jitter, apart from the shadow rays' (POV-Ray draws new random numbers).
    const std::uint64_t seed = math::Rng::Hash(lights::JitterSeed(at.p, index), 1);
    const Rgb share = color / double(area.size1 * area.size2);
    Rgb out(0.0);
    for (int v = 0; v < area.size2; ++v)
        for (int u = 0; u < area.size1; ++u) {
            const lights::LightRay ray =
                lights::RayToLight(light, at.p, lights::GridOffset(area, axis1, axis2, u, v, seed));
            const bool backside = glm::dot(at.n, ray.direction) < 1e-10;
            if (backside && finish.diffuseBack == 0.0) continue;
            const Rgb sample = share * lights::Attenuation(light, ray, at.p);
            out += FinishLight(finish, at,
                               {sample, ray.direction, static_cast<int>(index), light.shadowless});
        }
    return out;
}

}  // namespace nsc::render
