// POV-Ray's slope pattern: the angle of the surface normal (world space, turned to face the
// viewer; the pattern's transforms do not move it) against the slope direction, as
// asin(n . direction) / pi + 0.5 — 0 facing away, 0.5 perpendicular, 1 along it — then the
// range [low, high] stretched to [0, 1] (unclamped: the frequency wraps what lies outside).
// Measured against povray.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/pattern.h"

namespace nsc::texture {

inline double SlopeValue(const scene::Pattern& pattern, const glm::dvec3& normal) {
    const double c = std::clamp(glm::dot(normal, pattern.slopeDirection), -1.0, 1.0);
    const double value = std::asin(c) / 3.14159265358979323846 + 0.5;
    const double range = pattern.slopeHigh - pattern.slopeLow;
    return range != 0.0 ? (value - pattern.slopeLow) / range : value;
}

}  // namespace nsc::texture
