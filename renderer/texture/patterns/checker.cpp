#include "renderer/texture/patterns/checker.h"

#include <cmath>

namespace nsc::texture {

namespace {
// POV-Ray 3.7 nudges pattern coordinates up by EPSILON before the checker's floor(), so a
// plane exactly on a cell boundary does not flicker. Measured against povray 3.7.0.10: planes
// 5e-5 .. 5e-11 below an integer match only with 1e-10 (not the 1e-3 of older versions).
constexpr double kSmallTolerance = 1e-10;
}  // namespace

int CheckerBlock(const glm::dvec3& p) {
    const double sum = std::floor(p.x + kSmallTolerance) + std::floor(p.y + kSmallTolerance) +
                       std::floor(p.z + kSmallTolerance);
    if (!std::isfinite(sum)) return 0;
    return static_cast<int>(static_cast<long long>(std::fmod(sum, 2.0)) & 1);
}

}  // namespace nsc::texture
