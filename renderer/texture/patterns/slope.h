// POV-Ray's slope pattern: the angle of the surface normal (world space, turned to face the
// viewer; the pattern's transforms do not move it) against the slope direction, as
// asin(n . direction) / pi + 0.5 — 0 facing away, 0.5 perpendicular, 1 along it — then the
// range [low, high] stretched to [0, 1]. With `altitude`, the weighted sum of that and the
// pattern-space point's height along the altitude direction (its own range stretched the same
// way); with `point_at`, the direction is the unit vector from the surface point toward the
// point given (measured: POV-Ray 3.7.0). The value wraps
// into [0, 1) as POV-Ray's SlopePattern::EvaluateRaw does, 1 itself kept just below 1. Measured
// against povray.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/pattern.h"

namespace nsc::texture {

namespace slope_detail {
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
inline double Wrap(double v) {
    return v < 0.0 ? 1.0 + std::fmod(v, 1.0) : std::fmod(v, 1.0);
}
}  // namespace slope_detail

/// `normal`: the unit world normal; `point`: the pattern-space point (after warps), for the
/// altitude; `world`: the surface point, for point_at.
inline double SlopeValue(const scene::Pattern& pattern, const glm::dvec3& normal,
                         const glm::dvec3& point, const glm::dvec3& world) {
    using slope_detail::kEpsilon;
    using slope_detail::Wrap;
    double cosine;
    if (pattern.slopePointAt) {
        const glm::dvec3 toward = pattern.slopeDirection - world;
        const double length = glm::length(toward);
        cosine = length > 0.0 ? glm::dot(normal, toward / length) : 0.0;
    } else {
        cosine = glm::dot(normal, pattern.slopeDirection);
    }
    cosine = std::clamp(cosine, -1.0, 1.0);
    double slope = std::asin(cosine) / 3.14159265358979323846 * 2.0;
    slope = (slope + 1.0) * 0.5;
    const double range = pattern.slopeHigh - pattern.slopeLow;
    if (range != 0.0) slope = (slope - pattern.slopeLow) / range;
    if (pattern.altitudeWeight == 0.0) return slope == 1.0 ? slope - kEpsilon : Wrap(slope);
    double height = glm::dot(point, pattern.altitudeDirection);
    if (pattern.altitudeWidth != 0.0)
        height = (height - pattern.altitudeLow) / pattern.altitudeWidth;
    const double value = pattern.slopeWeight * slope + pattern.altitudeWeight * height;
    if (value - 1.0 < kEpsilon && value >= 1.0) return value - kEpsilon;
    return Wrap(value);
}

}  // namespace nsc::texture
