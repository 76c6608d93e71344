// The one pattern evaluator: POV-Ray 3.7's steps around each pattern's formula
// (renderer/texture/patterns/), in POV-Ray's order (docs/patterns.md):
//   1. the point is taken to pattern space (patternFromPoint, POV-Ray's inverse transform);
//   2. the warps act on it in the order of the pattern's list (renderer/texture/warps/: the
//      last one written first, with the transforms written between them), then the classic
//      turbulence displaces it — p + VectorTurbulence(p) * turbulence — except for marble
//      and wood, which fold their turbulence into their own formula instead;
//   3. each coordinate is held to +-1e17 (POV-Ray's COORDINATE_LIMIT);
//   4. the pattern's raw value;
//   5. for the continuous patterns: value * frequency + phase, wrapped by fmod(.., 1.00001)
//      (POV-Ray's constant) unless the frequency is 0, negatives lifted into [0, 1) by
//      subtracting their floor, then the wave shape. POV-Ray 3.7.0 does this for the block
//      patterns too (checker, brick, hexagon), but their frequency defaults to 0 (the parser
//      resolves that), so by default they keep 0/1 and 0/1/2 and ignore phase and wave... as
//      far as a wave leaves 0, 1 and 2 alone (triangle_wave turns 1 and 2 into 0);
//      `checker frequency 3` gives fmod(3, 1.00001) = 0.99998 in the odd cubes.
// Ripples and waves use the frequency and phase twice, as POV-Ray does: inside their formula
// and again in step 5. Their ten wave sources are POV-Ray's default number_of_waves (the
// description has no field for global_settings' number_of_waves).
#include "renderer/texture/pattern_value.h"

#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"
#include "renderer/texture/warps/warps.h"

namespace nsc::texture {

namespace {

using Kind = scene::Pattern::Kind;
using Wave = scene::Pattern::Wave;
namespace pv = patterns;

constexpr double kCoordinateLimit = 1.0e17;

bool FoldsTurbulenceIn(Kind kind) {
    return kind == Kind::Marble || kind == Kind::Wood;
}

double Limit(double v) {
    if (v > kCoordinateLimit) return kCoordinateLimit;
    if (v < -kCoordinateLimit) return -kCoordinateLimit;
    return v;
}

// POV-Ray 3.7 keeps the frequency, phase and poly_wave exponent in single precision.
double Single(double v) {
    return static_cast<double>(static_cast<float>(v));
}

double RawValue(const scene::Pattern& pattern, const glm::dvec3& p, int generator,
                FunctionRunner runFunction) {
    switch (pattern.kind) {
        case Kind::Function: {
            // POV-Ray wraps a value above 1 (only) into [0, 1); the frequency step lifts a
            // negative one.
            if (!runFunction || !pattern.function) return 0.0;
            const double v = runFunction(*pattern.function, p, generator);
            return v > 1.0 ? std::fmod(v, 1.0) : v;
        }
        case Kind::Agate:
            return pv::AgateValue(p, pattern, generator);
        case Kind::Boxed:
            return pv::BoxedValue(p);
        case Kind::Bozo:
            return pv::BozoValue(p, generator);
        case Kind::Brick:
            return pv::BrickValue(p, pattern);
        case Kind::Bumps:
            return pv::BumpsValue(p, generator);
        case Kind::Cells:
            return pv::CellsValue(p);
        case Kind::Checker:
            return pv::CheckerValue(p);
        case Kind::Crackle:
            return pv::CrackleValue(p, pattern, generator);
        case Kind::Cubic:
            return pv::CubicValue(p);
        case Kind::Cylindrical:
            return pv::CylindricalValue(p);
        case Kind::DensityFile:
            return pv::DensityFileValue(p, pattern);
        case Kind::Dents:
            return pv::DentsValue(p, generator);
        case Kind::Gradient:
            return pv::GradientValue(p, pattern);
        case Kind::Granite:
            return pv::GraniteValue(p, generator);
        case Kind::Hexagon:
            return pv::HexagonValue(p);
        case Kind::Julia:
            return pv::JuliaValue(p, pattern);
        case Kind::Leopard:
            return pv::LeopardValue(p);
        case Kind::Magnet:
            return pv::MagnetValue(p, pattern);
        case Kind::Mandel:
            return pv::MandelValue(p, pattern);
        case Kind::Marble:
            return pv::MarbleValue(p, pattern, generator);
        case Kind::Object:
            return pv::ObjectValue(p, pattern);
        case Kind::Onion:
            return pv::OnionValue(p);
        case Kind::Planar:
            return pv::PlanarValue(p);
        case Kind::Quilted:
            return pv::QuiltedValue(p, pattern);
        case Kind::Radial:
            return pv::RadialValue(p);
        case Kind::Ripples:
            return pv::RipplesValue(p, Single(pattern.frequency), Single(pattern.phase));
        case Kind::Spherical:
            return pv::SphericalValue(p);
        case Kind::Spiral1:
            return pv::Spiral1Value(p, pattern, generator);
        case Kind::Spiral2:
            return pv::Spiral2Value(p, pattern, generator);
        case Kind::Spotted:
            return pv::SpottedValue(p, generator);
        case Kind::Square:
            return pv::SquareValue(p);
        case Kind::Triangular:
            return pv::TriangularValue(p);
        case Kind::Tiling:
            return pv::TilingValue(p, pattern);
        case Kind::Pavement:
            return pv::PavementValue(p, pattern);
        case Kind::Waves:
            return pv::WavesValue(p, Single(pattern.frequency), Single(pattern.phase));
        case Kind::Wood:
            return pv::WoodValue(p, pattern);
        case Kind::Wrinkles:
            return pv::WrinklesValue(p, generator);
        case Kind::Aoi:
        case Kind::Slope:
        case Kind::PigmentPattern:
            return 0.0;  // no surface at a bare point (texture::PatternValueAt has one)
    }
    return 0.0;
}

double Shape(const scene::Pattern& pattern, double value) {
    // POV-Ray 3.7 keeps the frequency, phase and poly_wave exponent in single precision.
    const double frequency = static_cast<float>(pattern.frequency);
    const double phase = static_cast<float>(pattern.phase);
    if (frequency != 0.0) value = std::fmod(value * frequency + phase, 1.00001);
    if (value < 0.0) value -= std::floor(value);
    switch (pattern.wave) {
        case Wave::Ramp:
            return value;
        case Wave::Sine:
            return (1.0 + pv::Cycloidal(value)) * 0.5;
        case Wave::Triangle:
            return pv::TriangleWave(value);
        case Wave::Scallop:
            return std::fabs(pv::Cycloidal(value * 0.5));
        case Wave::Cubic:
            return value * value * ((-2.0 * value) + 3.0);
        case Wave::Poly:
            return std::pow(value, static_cast<double>(static_cast<float>(pattern.waveExponent)));
    }
    return value;
}

}  // namespace

glm::dvec3 PatternSpacePoint(const scene::Pattern& pattern, const glm::dvec3& point) {
    const glm::dmat4& m = pattern.patternFromPoint;
    glm::dvec3 p{m[0][0] * point.x + m[1][0] * point.y + m[2][0] * point.z + m[3][0],
                 m[0][1] * point.x + m[1][1] * point.y + m[2][1] * point.z + m[3][1],
                 m[0][2] * point.x + m[1][2] * point.y + m[2][2] * point.z + m[3][2]};
    for (const scene::Warp& warp : pattern.warps) p = warps::ApplyWarp(warp, p);
    if (pattern.hasTurbulence && !FoldsTurbulenceIn(pattern.kind)) {
        const glm::dvec3 d = VectorTurbulence(p, pattern.octaves, pattern.lambda, pattern.omega);
        p += d * pattern.turbulence;
    }
    return {Limit(p.x), Limit(p.y), Limit(p.z)};
}

double ShapedValue(const scene::Pattern& pattern, double raw) {
    return Shape(pattern, raw);
}

double PatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                    int globalNoiseGenerator) {
    return PatternValue(pattern, point, globalNoiseGenerator, nullptr);
}

double PatternValue(const scene::Pattern& pattern, const glm::dvec3& point,
                    int globalNoiseGenerator, FunctionRunner runFunction) {
    const int generator =
        pattern.noiseGenerator != 0 ? pattern.noiseGenerator : globalNoiseGenerator;
    const glm::dvec3 p = PatternSpacePoint(pattern, point);
    const double raw = RawValue(pattern, p, generator, runFunction);
    return Shape(pattern, raw);
}

}  // namespace nsc::texture
