// dents: the vector noise scaled by the cube of the scalar noise, so that dents are sparse
// (POV-Ray's dents normal: the scalar noise takes the pattern's generator, the vector noise the
// original lattice, as always in POV-Ray 3.7).
#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

void Dents(const scene::Normal& normal, const glm::dvec3& p, int generator, glm::dvec3& n) {
    double noise = Noise(p, NoiseGeneratorFromNumber(generator));
    noise = noise * noise * noise * Single(normal.amount);
    n += noise * VectorNoise(p);
}

}  // namespace nsc::texture::normals
