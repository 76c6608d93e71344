// boxed: 1 at the origin falling linearly to 0 on the surface of the cube |x|,|y|,|z| <= 1.
#include <algorithm>
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double BoxedValue(const glm::dvec3& p) {
    return ClipDensity(std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
}

}  // namespace nsc::texture::patterns
