// dents: the cube of the solid noise, so mostly low with sparse high spots.
#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double DentsValue(const glm::dvec3& p, int generator) {
    const double n = Noise(p, NoiseGeneratorFromNumber(generator));
    return n * n * n;
}

}  // namespace nsc::texture::patterns
