// wood: the distance from the z axis, with x and y each shifted by a sine of the vector
// turbulence (scaled by the turbulence's x and y); rings come from its default triangle wave.
#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double WoodValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    glm::dvec3 q{0.0, 0.0, 0.0};
    if (pattern.hasTurbulence) {
        const glm::dvec3 t = VectorTurbulence(p, pattern.octaves, pattern.lambda, pattern.omega);
        q.x = Cycloidal((p.x + t.x) * pattern.turbulence.x);
        q.y = Cycloidal((p.y + t.y) * pattern.turbulence.y);
    }
    q.x += p.x;
    q.y += p.y;
    return std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
}

}  // namespace nsc::texture::patterns
