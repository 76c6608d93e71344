// cylindrical: 1 on the y axis falling linearly to 0 at distance 1 from it, 0 beyond.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double CylindricalValue(const glm::dvec3& p) {
    return ClipDensity(std::sqrt(p.x * p.x + p.z * p.z));
}

}  // namespace nsc::texture::patterns
