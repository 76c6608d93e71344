// `parallel`: every ray toward the light runs along its axis (point_at toward the position),
// as from a light infinitely far away, and shadow rays stop at the plane through the light
// across that axis. An area light's samples each keep their own parallel direction, from the
// sample toward point_at (POV-Ray's ComputeOneWhiteLightRay).
#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"

namespace nsc::lights {

LightRay MakeParallel(const scene::Light& light, const glm::dvec3& center, const LightRay& ray,
                      bool sampled) {
    LightRay out;
    const glm::dvec3 back = sampled ? center - light.pointAt : light.position - light.pointAt;
    const double length = glm::length(back);
    if (!(length > 0)) return ray;
    out.direction = back / length;
    out.depth = ray.depth * glm::dot(out.direction, ray.direction);
    return out;
}

}  // namespace nsc::lights
