// The random numbers POV-Ray's cell patterns (cells, crackle) read by a hashed cell index: a
// fixed table, so a cell gets the same numbers wherever and whenever it is asked about.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

namespace nsc::texture::patterns {

/// Entry `index` (taken modulo the table's 32768 entries) of POV-Ray's pattern random table
/// (gPatternRands): the first 32768 draws of a default-seeded 32-bit Mersenne Twister, each
/// divided by 2^32, in [0, 1).
double CellRandom(std::size_t index);

/// The random point of the unit cube whose lowest corner is the integer point (x, y, z):
/// POV-Ray's IntPickInCube, three consecutive table entries from the cube's hash.
glm::dvec3 CellNucleus(int x, int y, int z);

}  // namespace nsc::texture::patterns
