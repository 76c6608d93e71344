// The raw values of POV-Ray 3.7's patterns, one function each (one file each), before the wave
// shape, frequency and phase; renderer/texture/pattern_value.cpp picks one by the pattern's kind
// and applies the steps all share (docs/patterns.md says what each computes).
//
// Each takes the point in pattern space (already transformed, and displaced by the turbulence
// warp for the patterns POV-Ray displaces), the pattern (for its own parameters and, for
// agate, marble, wood and the spirals, the turbulence they fold into their formula) and the
// resolved noise generator number (1, 2 or 3, as global_settings or the pattern names it).
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

#include "renderer/scene/pattern.h"

namespace nsc::texture::patterns {

/// POV-Ray's cycloidal(): the sine of a value taken as a fraction of a full turn. POV-Ray first
/// keeps the value's fractional part (of its magnitude, the sign put back on the sine) and
/// passes it through * 50000 / 50000; the sine of the whole value differs in the last bits,
/// by 1e-11 at 1e5.
inline double Cycloidal(double v) {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    if (v >= 0.0) return std::sin((v - std::floor(v)) * 50000.0 / 50000.0 * kTwoPi);
    return 0.0 - std::sin((0.0 - (v + std::floor(0.0 - v))) * 50000.0 / 50000.0 * kTwoPi);
}

/// POV-Ray's Triangle_Wave(): 0 at the integers, 1 halfway between, linear in between.
inline double TriangleWave(double v) {
    const double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::fabs(v));
    return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

double AgateValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator);
double BoxedValue(const glm::dvec3& p);
double BozoValue(const glm::dvec3& p, int generator);
double BrickValue(const glm::dvec3& p, const scene::Pattern& pattern);
double BumpsValue(const glm::dvec3& p, int generator);
double CellsValue(const glm::dvec3& p);
double CheckerValue(const glm::dvec3& p);
double CrackleValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator);
double CubicValue(const glm::dvec3& p);
double CylindricalValue(const glm::dvec3& p);
double DensityFileValue(const glm::dvec3& p, const scene::Pattern& pattern);
double DentsValue(const glm::dvec3& p, int generator);
double GradientValue(const glm::dvec3& p, const scene::Pattern& pattern);
double GraniteValue(const glm::dvec3& p, int generator);
double HexagonValue(const glm::dvec3& p);
double JuliaValue(const glm::dvec3& p, const scene::Pattern& pattern);
double LeopardValue(const glm::dvec3& p);
double MagnetValue(const glm::dvec3& p, const scene::Pattern& pattern);
double MandelValue(const glm::dvec3& p, const scene::Pattern& pattern);
double MarbleValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator);
/// 1 inside the pattern's object, 0 outside (and 0 where nothing answers inside).
double ObjectValue(const glm::dvec3& p, const scene::Pattern& pattern);
double OnionValue(const glm::dvec3& p);
double PlanarValue(const glm::dvec3& p);
double QuiltedValue(const glm::dvec3& p, const scene::Pattern& pattern);
double RadialValue(const glm::dvec3& p);
/// POV-Ray's wave sources, which the ripples and waves patterns and normals share:
/// global_settings' number_of_waves of them (10 by default, and always 10 while the scene is
/// read, as POV-Ray sets them up for the render only). Source i has its centre and its own
/// frequency (waves only); the first n are the same whatever n is.
inline constexpr int kDefaultWaveCount = 10;
inline constexpr int kMaxWaveCount = 4096;  ///< nsc's limit (the language warns above it)
/// `count` held to [1, kMaxWaveCount].
inline int WaveCount(int count) {
    return count < 1 ? 1 : count > kMaxWaveCount ? kMaxWaveCount : count;
}
const glm::dvec3& WaveSource(int i);
double WaveFrequency(int i);
/// ripples and waves take the (single-precision) frequency and phase, which they use inside,
/// and the number of wave sources.
double RipplesValue(const glm::dvec3& p, double frequency, double phase,
                    int waveCount = kDefaultWaveCount);
double WavesValue(const glm::dvec3& p, double frequency, double phase,
                  int waveCount = kDefaultWaveCount);
double SphericalValue(const glm::dvec3& p);
double Spiral1Value(const glm::dvec3& p, const scene::Pattern& pattern, int generator);
double Spiral2Value(const glm::dvec3& p, const scene::Pattern& pattern, int generator);
double SpottedValue(const glm::dvec3& p, int generator);
double SquareValue(const glm::dvec3& p);
double TriangularValue(const glm::dvec3& p);
/// tiling N (tiling.cpp); the Penrose tilings 25 to 27 (tiling_penrose.cpp) on x and z:
/// PenroseValue is P2 (kites and darts) or, with `rhombs`, P3; PenrosePentagonsValue is P1.
double TilingValue(const glm::dvec3& p, const scene::Pattern& pattern);
double PenroseValue(double x, double z, bool rhombs);
double PenrosePentagonsValue(double x, double z);
/// pavement (pavement.cpp): cells of pattern.pavementSides sides.
double PavementValue(const glm::dvec3& p, const scene::Pattern& pattern);
double WoodValue(const glm::dvec3& p, const scene::Pattern& pattern);
double WrinklesValue(const glm::dvec3& p, int generator);

/// The scalar turbulence agate, marble and the spirals add (POV-Ray's Turbulence() with the
/// pattern's octaves, lambda and omega).
double PatternTurbulence(const glm::dvec3& p, const scene::Pattern& pattern, int generator);

/// The density clip of spherical, cylindrical, boxed and planar: 1 - d inside the unit
/// distance, 0 beyond it (and 1 for a negative d, which cannot occur).
inline double ClipDensity(double d) {
    if (d < 0.0) return 1.0;
    if (d > 1.0) return 0.0;
    return 1.0 - d;
}

}  // namespace nsc::texture::patterns
