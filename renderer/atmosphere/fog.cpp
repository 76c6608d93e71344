#include "renderer/atmosphere/fog.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/scene/description.h"
#include "renderer/texture/noise.h"

namespace nsc::atmosphere {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

// The depth turbulence leaves of `depth`, the turbulence sampled at `middle`.
double TurbulentDepth(const scene::Fog& fog, const glm::dvec3& middle, double depth,
                      int noiseGenerator) {
    const glm::dvec3 p = middle * fog.turbulence;
    // The further away, the less influence turbulence has.
    const double k = std::exp(-depth / fog.distance);
    const double t = texture::Turbulence(p, fog.octaves, fog.lambda, fog.omega,
                                         texture::NoiseGeneratorFromNumber(noiseGenerator));
    return depth * (1.0 - k * std::min(1.0, t * fog.turbDepth));
}

}  // namespace

double ConstantFogAttenuation(const scene::Fog& fog, const glm::dvec3& origin,
                              const glm::dvec3& direction, double depth, int noiseGenerator) {
    if (fog.turbulent)
        depth = TurbulentDepth(fog, origin + direction * (depth / 2.0), depth, noiseGenerator);
    return std::exp(-depth / fog.distance);
}

double GroundFogAttenuation(const scene::Fog& fog, const glm::dvec3& origin,
                            const glm::dvec3& direction, double depth, int noiseGenerator) {
    const glm::dvec3 p1 = origin;
    const glm::dvec3 p2 = p1 + direction * depth;
    const double start = (glm::dot(p1, fog.up) - fog.offset) / fog.altitude;
    const double end = (glm::dot(p2, fog.up) - fog.offset) / fog.altitude;
    // The mean density between the two heights: 1 below the offset, 1 / (1 + h^2) above,
    // whose integral is atan(h).
    double density;
    if (start <= 0.0) {
        density = end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
    } else if (end <= 0.0) {
        density = (std::atan(start) - end) / (start - end);
    } else {
        const double delta = start - end;
        density = std::fabs(delta) > kEpsilon ? (std::atan(start) - std::atan(end)) / delta
                                              : 1.0 / (start * start + 1.0);
    }
    if (fog.turbulent) depth = TurbulentDepth(fog, (p1 + p2) * 0.5, depth, noiseGenerator);
    return std::exp(-depth * density / fog.distance);
}

RayColor ApplyFogs(const std::vector<scene::Fog>& fogs, const glm::dvec3& origin,
                   const glm::dvec3& direction, double depth, RayColor color, int noiseGenerator) {
    glm::dvec3 attenuation(1.0);  // the part of the ray's own colour that arrives
    glm::dvec3 added(0.0);        // the colour the fogs put in its place
    for (const scene::Fog& fog : fogs) {
        if (!(std::fabs(fog.distance) > kEpsilon)) continue;
        double att = fog.type == 2
                         ? GroundFogAttenuation(fog, origin, direction, depth, noiseGenerator)
                         : ConstantFogAttenuation(fog, origin, direction, depth, noiseGenerator);
        att = std::max(att, fog.color.transmit);
        const glm::dvec3 rgb(fog.color.r, fog.color.g, fog.color.b);
        attenuation *= att * ((1.0 - fog.color.filter) + fog.color.filter * rgb);
        added += (1.0 - att) * rgb;
    }
    color.rgb = added + attenuation * color.rgb;
    color.transmit *= scene::Greyscale(attenuation.x, attenuation.y, attenuation.z);
    return color;
}

}  // namespace nsc::atmosphere
