// square: the x-z plane paved with unit squares of four values, by the parity of the square's
// floor(x) and floor(z): even/even 0, even/odd 1, odd/odd 2, odd/even 3.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double SquareValue(const glm::dvec3& p) {
    const int x = static_cast<int>(std::floor(p.x));
    const int z = static_cast<int>(std::floor(p.z));
    if (x & 1) return (z & 1) ? 2.0 : 3.0;
    return (z & 1) ? 1.0 : 0.0;
}

}  // namespace nsc::texture::patterns
