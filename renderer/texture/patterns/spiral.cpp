// spiral1 and spiral2: arms winding around the z axis. spiral1 is z + r + arms * angle / 2pi
// (plus the turbulence, x component times the scalar turbulence); spiral2 folds that through
// a triangle wave and adds the triangle wave of r.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

constexpr double kPi = 3.1415926535897932384626;

// z + r + arms * phi / 2pi + turbulence, phi the angle in the x-y plane measured POV-Ray's way.
double Winding(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    const double push = pattern.hasTurbulence
                            ? pattern.turbulence.x * PatternTurbulence(p, pattern, generator)
                            : 0.0;
    const double r = std::sqrt(p.x * p.x + p.y * p.y);
    double phi = 0.0;
    if (r != 0.0) {
        phi = p.x < 0.0 ? 3.0 * (kPi / 2.0) - std::asin(p.y / r) : kPi / 2.0 + std::asin(p.y / r);
    }
    return p.z + r + static_cast<double>(pattern.arms) * phi / (2.0 * kPi) + push;
}

}  // namespace

double Spiral1Value(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    return Winding(p, pattern, generator);
}

double Spiral2Value(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    const double winding = TriangleWave(Winding(p, pattern, generator));
    return TriangleWave(std::sqrt(p.x * p.x + p.y * p.y)) + winding;
}

}  // namespace nsc::texture::patterns
