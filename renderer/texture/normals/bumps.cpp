// bumps: the vector noise at the point, times the amount (POV-Ray's bumps normal).
#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

void Bumps(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise&, glm::dvec3& n) {
    n += Single(normal.amount) * VectorNoise(p);
}

}  // namespace nsc::texture::normals
