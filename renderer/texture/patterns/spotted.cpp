// spotted: POV-Ray's solid noise at the point, in [0, 1].
#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double SpottedValue(const glm::dvec3& p, int generator) {
    return Noise(p, NoiseGeneratorFromNumber(generator));
}

}  // namespace nsc::texture::patterns
