// The spotlight: a point light limited to a cone around point_at. Full light within `radius`
// degrees of the axis, none beyond `falloff`, POV-Ray's cubic spline between; `tightness`
// raises the cosine to that power everywhere inside (POV-Ray's Attenuate_Light).
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"

namespace nsc::lights {

double SpotCone(const scene::Light& light, const LightRay& ray, const glm::dvec3&) {
    const glm::dvec3 axis = light.pointAt - light.position;
    const double length = glm::length(axis);
    if (!(length > 1e-10)) return 0.0;
    // The angle between the axis and the light's way to the point: the ray points to the
    // light, so its reverse (a point beyond a parallel light's plane keeps it unreversed).
    double cosTheta = glm::dot(ray.direction, axis / length);
    if (ray.depth > 0.0) cosTheta = -cosTheta;
    if (cosTheta <= 0.0) return 0.0;
    double a = std::pow(cosTheta, light.tightness);
    const double cosRadius = std::cos(light.radius * M_PI / 180.0);
    const double cosFalloff = std::cos(light.falloff * M_PI / 180.0);
    if (cosRadius > 0.0 && cosTheta < cosRadius) a *= CubicSpline(cosFalloff, cosRadius, cosTheta);
    return a;
}

}  // namespace nsc::lights
