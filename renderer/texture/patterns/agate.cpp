// agate: bands along z, bent by the pattern's turbulence scaled by agate_turb.
#include <algorithm>
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double AgateValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    const double bend = pattern.agateTurbulence * PatternTurbulence(p, pattern, generator);
    double v = 0.5 * (Cycloidal(1.3 * bend + 1.1 * p.z) + 1.0);
    if (v < 0.0) return 0.0;
    return std::pow(std::min(1.0, v), 0.77);
}

}  // namespace nsc::texture::patterns
