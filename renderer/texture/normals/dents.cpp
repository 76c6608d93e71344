// dents: the vector noise scaled by the cube of the scalar noise, so that dents are sparse
// (POV-Ray's dents normal: the scalar noise takes the pattern's generator, the vector noise the
// original lattice, as always in POV-Ray 3.7).
#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

void Dents(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
           glm::dvec3& n) {
    double value = Noise(p, NoiseGeneratorFromNumber(noise.generator));
    value = value * value * value * Single(normal.amount);
    n += value * VectorNoise(p);
}

}  // namespace nsc::texture::normals
