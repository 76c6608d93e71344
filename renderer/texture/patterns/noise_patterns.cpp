// bozo, spotted and bumps: the solid noise itself (they differ only in their default colour
// maps, and bumps in normals); dents: its cube.
#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double PatternTurbulence(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    return Turbulence(p, pattern.octaves, pattern.lambda, pattern.omega,
                      NoiseGeneratorFromNumber(generator));
}

}  // namespace nsc::texture::patterns
