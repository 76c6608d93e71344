// checker (as a value): 0 or 1 by the parity of floor(x + 1e-10) + floor(y + 1e-10) +
// floor(z + 1e-10). (checker.cpp is the pigment's colour chooser.)
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double CheckerValue(const glm::dvec3& p) {
    constexpr double kEpsilon = 1e-10;
    const int sum = static_cast<int>(std::floor(p.x + kEpsilon) + std::floor(p.y + kEpsilon) +
                                     std::floor(p.z + kEpsilon));
    return (sum & 1) ? 1.0 : 0.0;
}

}  // namespace nsc::texture::patterns
