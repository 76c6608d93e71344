// cells: one random value per unit cube, the cube of floor(p + 1e-10) (floor, not truncation,
// so the cubes around the axes are not mirrored).
#include <algorithm>
#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/cell_random.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double CellsValue(const glm::dvec3& p) {
    constexpr double kEpsilon = 1.0e-10;
    const int x = static_cast<int>(std::floor(p.x + kEpsilon));
    const int y = static_cast<int>(std::floor(p.y + kEpsilon));
    const int z = static_cast<int>(std::floor(p.z + kEpsilon));
    return std::min(CellRandom(static_cast<std::size_t>(LatticeHash3(x, y, z))), 1.0);
}

}  // namespace nsc::texture::patterns
