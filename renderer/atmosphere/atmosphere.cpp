#include "renderer/atmosphere/atmosphere.h"

#include "renderer/atmosphere/fog.h"
#include "renderer/atmosphere/rainbow.h"
#include "renderer/atmosphere/sky_sphere.h"

namespace nsc::atmosphere {

bool HasAtmosphere(const scene::Description& scene) {
    return !scene.fogs.empty() || !scene.rainbows.empty();
}

RayColor MissColor(const scene::Description& scene, const glm::dvec3& direction) {
    return SkyColor(scene.skySphere ? &*scene.skySphere : nullptr, scene.settings.background,
                    direction, scene.settings.noiseGenerator);
}

RayColor ApplyAtmosphere(const scene::Description& scene, const glm::dvec3& origin,
                         const glm::dvec3& direction, double depth, RayColor color) {
    if (!scene.rainbows.empty()) color = ApplyRainbows(scene.rainbows, direction, depth, color);
    if (!scene.fogs.empty())
        color =
            ApplyFogs(scene.fogs, origin, direction, depth, color, scene.settings.noiseGenerator);
    return color;
}

}  // namespace nsc::atmosphere
