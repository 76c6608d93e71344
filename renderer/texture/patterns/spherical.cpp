// spherical: 1 at the origin falling linearly to 0 at distance 1, 0 beyond.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double SphericalValue(const glm::dvec3& p) {
    return ClipDensity(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z));
}

}  // namespace nsc::texture::patterns
