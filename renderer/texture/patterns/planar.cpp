// planar: 1 on the plane y = 0 falling linearly to 0 at |y| = 1.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double PlanarValue(const glm::dvec3& p) {
    return ClipDensity(std::fabs(p.y));
}

}  // namespace nsc::texture::patterns
