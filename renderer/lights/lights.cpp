// The table of light kinds, and what every kind shares: the parallel modifier applied to the
// kind's ray, and the fade with distance.
#include "renderer/lights/lights.h"

#include <cmath>

namespace nsc::lights {

namespace {

// One row per scene::Light::Kind, in its order.
constexpr LightKind kLightKinds[] = {
    {scene::Light::Kind::Point, "point", PointRay, NoCone},
    {scene::Light::Kind::Spot, "spotlight", PointRay, SpotCone},
    {scene::Light::Kind::Cylinder, "cylinder", CylinderRay, CylinderCone},
};

}  // namespace

const LightKind& KindOf(scene::Light::Kind kind) {
    for (const LightKind& k : kLightKinds)
        if (k.kind == kind) return k;
    return kLightKinds[0];
}

LightRay RayToLight(const scene::Light& light, const glm::dvec3& p, const glm::dvec3& offset) {
    const glm::dvec3 center = light.position + offset;
    LightRay ray = KindOf(light.kind).ray(light, center, p);
    if (light.parallel) ray = MakeParallel(light, center, ray, light.area.has_value());
    return ray;
}

double Fade(const scene::Light& light, double depth) {
    // POV-Ray 3.7 fades only with both given: fade_power alone (distance 0) changes nothing.
    if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > 1e-10)
        return 2.0 / (1.0 + std::pow(std::max(depth, 0.0) / light.fadeDistance, light.fadePower));
    return 1.0;
}

double Attenuation(const scene::Light& light, const LightRay& ray, const glm::dvec3& p) {
    const double cone = KindOf(light.kind).cone(light, ray, p);
    return cone > 0.0 ? cone * Fade(light, ray.depth) : 0.0;
}

double CubicSpline(double low, double high, double pos) {
    if (pos < low) return 0.0;
    if (pos >= high) return 1.0;
    pos = (pos - low) / (high - low);
    return (3 - 2 * pos) * pos * pos;
}

}  // namespace nsc::lights
