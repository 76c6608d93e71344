// radial: the angle around the y axis as a fraction of a turn, starting a quarter turn in
// (0.25 + (atan2(x, z) + pi) / 2pi, so up to 1.25 before the frequency step wraps it); 0.25
// within 0.001 of the axis.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double RadialValue(const glm::dvec3& p) {
    constexpr double kPi = 3.1415926535897932384626;
    if (std::fabs(p.x) < 0.001 && std::fabs(p.z) < 0.001) return 0.25;
    return 0.25 + (std::atan2(p.x, p.z) + kPi) / (2.0 * kPi);
}

}  // namespace nsc::texture::patterns
