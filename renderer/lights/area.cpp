// area_light: a grid of size1 x size2 point lights spread over two axes around the light's
// position, for soft shadows. The grid's corners are traced first; a quarter is split further
// while its level is below `adaptive` or two neighbouring corners differ (by more than 0.1 in
// the sum of their channels), and the quarters' averages are averaged again: POV-Ray's
// TraceAreaLightSubsetShadowRay, whose default `adaptive 100` traces every grid point. Each grid
// point is traced once per lit point. Jitter moves a grid point by up to half a cell on each
// axis, by a hash of the lit point, the light and the grid point (POV-Ray draws it from a
// random stream, so jittered penumbrae agree with POV-Ray's statistically, not pixel by pixel).
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/lights/lights.h"
#include "renderer/math/rng.h"

namespace nsc::lights {

namespace {

std::uint64_t Bits(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

// A uniform number in [0, 1) for grid point (u, v) on `axis` (0 or 1) of the seed's point.
double JitterNumber(std::uint64_t seed, int u, int v, int axis) {
    const std::uint64_t h =
        math::Rng::Hash(seed, static_cast<std::uint64_t>(u) << 32 | static_cast<std::uint32_t>(v),
                        static_cast<std::uint64_t>(axis));
    return static_cast<double>(h >> 11) * 0x1p-53;
}

double ColourDistance(const Rgb& a, const Rgb& b) {
    return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

// The traced grid points of one lit point (NaN: not traced yet).
struct Grid {
    const scene::Light& light;
    const scene::AreaLight& area;
    glm::dvec3 p, axis1, axis2;
    Rgb color;
    std::uint64_t seed;
    const ShadowFunction& shadow;
    std::vector<Rgb> samples;

    Rgb Sample(int u, int v) {
        Rgb& s = samples[static_cast<std::size_t>(u) * area.size2 + v];
        if (std::isnan(s.x)) {
            const glm::dvec3 offset = GridOffset(area, axis1, axis2, u, v, seed);
            s = shadow(RayToLight(light, p, offset), color);
        }
        return s;
    }

    Rgb Subset(int u1, int v1, int u2, int v2, int level) {
        Rgb corner[4] = {Sample(u1, v1), Sample(u2, v1), Sample(u1, v2), Sample(u2, v2)};
        if (u2 - u1 > 1 || v2 - v1 > 1) {
            if (level < area.adaptive || ColourDistance(corner[0], corner[1]) > 0.1 ||
                ColourDistance(corner[1], corner[3]) > 0.1 ||
                ColourDistance(corner[3], corner[2]) > 0.1 ||
                ColourDistance(corner[2], corner[0]) > 0.1) {
                // Split at the middle: the lower halves end at its floor, the upper ones start
                // at its ceiling (an odd count shares the middle line).
                const int uLow = (u1 + u2) / 2, uHigh = (u1 + u2 + 1) / 2;
                const int vLow = (v1 + v2) / 2, vHigh = (v1 + v2 + 1) / 2;
                corner[0] = Subset(u1, v1, uLow, vLow, level + 1);
                corner[1] = Subset(uHigh, v1, u2, vLow, level + 1);
                corner[2] = Subset(u1, vHigh, uLow, v2, level + 1);
                corner[3] = Subset(uHigh, vHigh, u2, v2, level + 1);
            }
        }
        return (corner[0] + corner[1] + corner[2] + corner[3]) * 0.25;
    }
};

}  // namespace

std::uint64_t JitterSeed(const glm::dvec3& p, std::size_t lightIndex) {
    return math::Rng::Hash(Bits(p.x) ^ (Bits(p.z) << 1), Bits(p.y), lightIndex);
}

void GridAxes(const scene::Light& light, const glm::dvec3& p, glm::dvec3& axis1,
              glm::dvec3& axis2) {
    const scene::AreaLight& area = *light.area;
    axis1 = area.axis1;
    axis2 = area.axis2;
    if (!area.orient) return;
    // A square across the way to the light's centre, its side the first axis's length; the
    // helper vector avoids the way itself (POV-Ray's choice of y near the z axis, else z).
    const glm::dvec3 d = RayToLight(light, p).direction;
    const glm::dvec3 helper =
        std::abs(std::abs(d.z) - 1.0) < 0.01 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    const double side = glm::length(area.axis1);
    const glm::dvec3 a1 = glm::cross(d, helper);
    const double l1 = glm::length(a1);
    if (!(l1 > 0)) return;
    axis1 = a1 / l1;
    const glm::dvec3 a2 = glm::cross(d, axis1);
    axis2 = a2 / glm::length(a2) * side;
    axis1 *= side;
}

glm::dvec3 GridOffset(const scene::AreaLight& area, const glm::dvec3& axis1,
                      const glm::dvec3& axis2, int u, int v, std::uint64_t seed) {
    double ju = u, jv = v;
    if (area.jitter) {
        ju += JitterNumber(seed, u, v, 0) - 0.5;
        jv += JitterNumber(seed, u, v, 1) - 0.5;
    }
    if (area.circular) {
        // The square grid mapped onto the disc shell by shell: a point keeps its direction
        // from the centre, at the distance of its square shell (POV-Ray's mapping; the
        // 0.001 keeps the centre off the exact middle).
        ju = ju / (area.size1 - 1) - 0.5 + 0.001;
        jv = jv / (area.size2 - 1) - 0.5 + 0.001;
        double scale = std::max(std::abs(ju), std::abs(jv)) / std::sqrt(ju * ju + jv * jv);
        return axis1 * (ju * scale) + axis2 * (jv * scale);
    }
    glm::dvec3 offset(0.0);
    if (area.size1 > 1) offset += axis1 * (ju / (area.size1 - 1) - 0.5);
    if (area.size2 > 1) offset += axis2 * (jv / (area.size2 - 1) - 0.5);
    return offset;
}

Rgb AreaShadow(const scene::Light& light, const glm::dvec3& p, const Rgb& color, std::uint64_t seed,
               const ShadowFunction& shadow) {
    const scene::AreaLight& area = *light.area;
    Grid grid{light, area, p, {}, {}, color, seed, shadow, {}};
    GridAxes(light, p, grid.axis1, grid.axis2);
    grid.samples.assign(static_cast<std::size_t>(area.size1) * area.size2, Rgb(std::nan("")));
    return grid.Subset(0, 0, area.size1 - 1, area.size2 - 1, 0);
}

}  // namespace nsc::lights
