// POV-Ray 3.7's solid noise and turbulence, value for value.
//
// Design note. Noise patterns, turbulence warps and the language's vturbulence() must give the
// numbers POV-Ray gives, or textures and parse-time values drift from the scenes they were
// written for. So this is POV-Ray's algorithm (see docs/noise.md), not a better noise: the same
// lattice, the same tables (regenerated from POV-Ray's random generator, or its literal data
// where that is all there is), the same range fixes, and the same order of floating-point
// operations, so results agree to the last bit or nearly (noise_test.cpp).
//
// Pure functions of their arguments: the tables are built once, on first use (thread-safe), and
// nothing changes after. The library (nsc_noise) depends on GLM only, so that both the
// renderer and the language link it.
#pragma once

#include <glm/vec3.hpp>

namespace nsc::texture {

/// POV-Ray's `global_settings { noise_generator N }`.
enum class NoiseGenerator {
    Original = 1,        ///< POV-Ray 3.1's lattice noise, offset into [0, 1] and clamped
    RangeCorrected = 2,  ///< the same noise stretched to fill [0, 1] (POV-Ray's default)
    Perlin = 3,          ///< Perlin's gradient noise, scaled into [0, 1]
};

/// The generator POV-Ray uses for the number N: 2 and 3 are themselves, anything else is the
/// original (as POV-Ray's noise tests only for 2 and 3).
NoiseGenerator NoiseGeneratorFromNumber(int n);

/// Scalar noise at p, in [0, 1]: POV-Ray's Noise(p, generator).
double Noise(const glm::dvec3& p, NoiseGenerator generator);

/// Vector noise at p, each component about -1.06 to 1.04 and not clamped: POV-Ray's DNoise.
/// It has no generator: POV-Ray 3.7 always uses the original lattice for it.
glm::dvec3 VectorNoise(const glm::dvec3& p);

/// Fractal sum of `octaves` noise layers (one at least): layer i (from 0) is sampled at
/// p * lambda^i and weighted by omega^i. POV-Ray's Turbulence(); for generators 2 and 3 each
/// layer is 2 * noise - 0.5 and the first one alone is clamped to [0, 1], as there. lambda and
/// omega are taken at float precision, as POV-Ray stores them.
double Turbulence(const glm::dvec3& p, int octaves, double lambda, double omega,
                  NoiseGenerator generator);

/// The same sum of VectorNoise layers: POV-Ray's DTurbulence, behind vturbulence().
glm::dvec3 VectorTurbulence(const glm::dvec3& p, int octaves, double lambda, double omega);

/// POV-Ray's Hash3d(a, b, c): the lattice's permutation of 0..4095 applied to the low 12 bits
/// of each integer in turn, the number the cell patterns (cells, crackle) pick their random
/// values by (facets too); 0 to 4095.
int LatticeHash3(int a, int b, int c);

}  // namespace nsc::texture
