// The point light: light from one point, equally in every direction.
#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"

namespace nsc::lights {

LightRay PointRay(const scene::Light&, const glm::dvec3& center, const glm::dvec3& p) {
    LightRay ray;
    const glm::dvec3 toLight = center - p;
    ray.depth = glm::length(toLight);
    // At the light itself there is no direction; the caller lights nothing at depth 0.
    if (ray.depth > 0) ray.direction = toLight / ray.depth;
    return ray;
}

double NoCone(const scene::Light&, const LightRay&, const glm::dvec3&) {
    return 1.0;
}

}  // namespace nsc::lights
