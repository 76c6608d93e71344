// marble: x, pushed along by the turbulence (its x component times the scalar turbulence); the
// turbulence is not also applied as a warp. Marble's bands come from its default triangle wave.
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double MarbleValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    const double push = pattern.hasTurbulence
                            ? pattern.turbulence.x * PatternTurbulence(p, pattern, generator)
                            : 0.0;
    return p.x + push;
}

}  // namespace nsc::texture::patterns
