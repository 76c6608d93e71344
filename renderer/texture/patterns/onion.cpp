// onion: the distance from the origin, wrapped into [0, 1): concentric shells.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double OnionValue(const glm::dvec3& p) {
    return std::fmod(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), 1.0);
}

}  // namespace nsc::texture::patterns
