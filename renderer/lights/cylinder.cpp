// The cylinder light: parallel light along its axis (position toward point_at), limited to a
// cylinder around it. Full light within `radius` of the axis, none beyond `falloff`, POV-Ray's
// cubic spline between, `tightness` the power of the falloff; nothing behind the light's
// position (POV-Ray's ComputeOneWhiteLightRay and Attenuate_Light).
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"

namespace nsc::lights {

LightRay CylinderRay(const scene::Light& light, const glm::dvec3& center, const glm::dvec3& p) {
    LightRay ray;
    const glm::dvec3 back = center - light.pointAt;
    const double length = glm::length(back);
    if (!(length > 0)) return ray;
    ray.direction = back / length;
    // The shadow ray runs to the plane through the light's centre across the axis.
    ray.depth = glm::dot(center - p, ray.direction);
    return ray;
}

double CylinderCone(const scene::Light& light, const LightRay&, const glm::dvec3& p) {
    const glm::dvec3 axis = light.pointAt - light.position;
    const double length = glm::length(axis);
    if (!(length > 1e-10)) return 0.0;
    const glm::dvec3 direction = axis / length;
    const glm::dvec3 fromLight = p - light.position;
    const double along = glm::dot(fromLight, direction);
    if (along <= 0.0) return 0.0;
    const double off = glm::length(fromLight - along * direction);
    if (!(off < light.falloff)) return 0.0;
    const double dist = 1.0 - off / light.falloff;
    double a = std::pow(dist, light.tightness);
    if (light.radius > 0.0 && off > light.radius)
        a *= CubicSpline(0.0, 1.0 - light.radius / light.falloff, dist);
    return a;
}

}  // namespace nsc::lights
