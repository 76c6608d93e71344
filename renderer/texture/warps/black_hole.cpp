// warp { black_hole }: points within the radius of the centre are drawn toward it (pushed away
// when inverse) by `((r - d) / r)^falloff × strength` of their offset, at most all of it. With
// repeat the hole recurs in every block of the repeat vector, each centre moved by the block's
// random offset times the turbulence vector (POV-Ray's warp random table at the block's hash).
#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/cell_random.h"
#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 BlackHoleWarp(const scene::Warp& warp, const glm::dvec3& p) {
    constexpr double kEpsilon = 1.0e-10;
    glm::dvec3 center = warp.center;
    if (warp.repeat) {
        int block[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i)
            if (warp.repeatVector[i] >= kEpsilon)
                block[i] = static_cast<int>(std::floor(p[i] / warp.repeatVector[i]));
        if (warp.uncertain) {
            const auto seed = static_cast<std::size_t>(LatticeHash3(block[0], block[1], block[2]));
            for (int i = 0; i < 3; ++i)
                center[i] += patterns::CellRandom(seed + i) * warp.uncertainty[i];
        }
        for (int i = 0; i < 3; ++i) center[i] += warp.repeatVector[i] * block[i];
    }
    glm::dvec3 delta = p - center;
    const double length = std::sqrt(delta.x * delta.x + delta.y * delta.y + delta.z * delta.z);
    if (length >= warp.radius || warp.type != 0) return p;
    const double fromEdge = (warp.radius - length) / warp.radius;
    double strength = std::pow(fromEdge, warp.falloff) * warp.strength;
    if (strength > 1.0) strength = 1.0;
    delta *= warp.inverse ? -strength : strength;
    return p + delta;
}

}  // namespace nsc::texture::warps
