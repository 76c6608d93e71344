// leopard: the square of the mean of sin x, sin y and sin z — regular spots.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double LeopardValue(const glm::dvec3& p) {
    const double mean = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
    return mean * mean;
}

}  // namespace nsc::texture::patterns
