// wrinkles: ten octaves of the vector noise at p, 2p, 4p, ..., each component's magnitude
// divided by its octave's scale, summed, times the amount (POV-Ray's wrinkles normal).
#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

void Wrinkles(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise&, glm::dvec3& n) {
    glm::dvec3 sum(0.0);
    double scale = 1.0;
    for (int i = 0; i < 10; ++i, scale *= 2.0) {
        const glm::dvec3 v = VectorNoise(p * scale);
        sum.x += std::fabs(v.x / scale);
        sum.y += std::fabs(v.y / scale);
        sum.z += std::fabs(v.z / scale);
    }
    n += Single(normal.amount) * sum;
}

}  // namespace nsc::texture::normals
