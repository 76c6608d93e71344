// gradient: the point's projection on the gradient direction (POV-Ray normalises the vector it
// is given, multiplying by the reciprocal of its length: 0.6 of <3, 0, 4> is then a bit above
// 0.6, which shows at x = 1e5), wrapped into [0, 1] only above 1 (negative values are left to
// the frequency step, which wraps them).
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double GradientValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    glm::dvec3 g = pattern.gradient;
    const double length2 = g.x * g.x + g.y * g.y + g.z * g.z;
    if (length2 != 1.0 && length2 != 0.0) g *= 1.0 / std::sqrt(length2);
    const double d = p.x * g.x + p.y * g.y + p.z * g.z;
    return d > 1.0 ? std::fmod(d, 1.0) : d;
}

}  // namespace nsc::texture::patterns
