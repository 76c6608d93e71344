#include "renderer/texture/patterns/cell_random.h"

#include <array>
#include <cstdint>
#include <random>

#include "renderer/texture/noise.h"

namespace nsc::texture::patterns {

namespace {

constexpr std::size_t kTableSize = 32768;

// POV-Ray fills its table with boost's uniform_real over mt19937 (the default seed, 5489),
// which takes one 32-bit draw per number and divides it by 2^32; std::mt19937 with its
// default seed is the same generator.
const std::array<double, kTableSize>& Table() {
    static const std::array<double, kTableSize> table = [] {
        std::array<double, kTableSize> t{};
        std::mt19937 engine;
        for (double& v : t) v = static_cast<double>(engine()) / 4294967296.0;
        return t;
    }();
    return table;
}

}  // namespace

double CellRandom(std::size_t index) {
    return Table()[index % kTableSize];
}

glm::dvec3 CellNucleus(int x, int y, int z) {
    const auto seed = static_cast<std::size_t>(LatticeHash3(x & 0xFFF, y & 0xFFF, z & 0xFFF));
    return {x + CellRandom(seed), y + CellRandom(seed + 1), z + CellRandom(seed + 2)};
}

}  // namespace nsc::texture::patterns
