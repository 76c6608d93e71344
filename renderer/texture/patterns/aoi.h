// POV-Ray's aoi (angle of incidence) pattern: the angle between the surface normal (turned to
// face the viewer) and the ray, over pi: 1 facing the ray head-on, 0.5 at grazing incidence
// (measured against povray).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace nsc::texture {

/// `normal` the unperturbed normal facing the viewer, `rayDirection` unit.
inline double AoiValue(const glm::dvec3& normal, const glm::dvec3& rayDirection) {
    const double c = std::clamp(glm::dot(normal, rayDirection), -1.0, 1.0);
    return std::acos(c) / 3.14159265358979323846;
}

}  // namespace nsc::texture
