// brick: 0 in the mortar, 1 in the bricks. Courses of brickSize.y; every other course is
// offset by half a brick along x and z; the mortar is `mortar` thick (in the same units).
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

// The fraction of v in [0, 1), computed as POV-Ray does: truncation, then +1 if negative.
double Fraction(double v) {
    double f = v - static_cast<double>(static_cast<int>(v));
    if (f < 0.0) f += 1.0;
    return f;
}

}  // namespace

double BrickValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    constexpr double kEpsilon = 1e-10;
    // POV-Ray keeps the mortar in single precision: 0.1 is 0.10000000149, which decides a
    // point on the mortar's edge far out (x = -3e7 + 0.1).
    const double mortar = static_cast<float>(pattern.mortar);
    const double shift = kEpsilon + mortar;
    const double x = p.x + shift;
    const double y = p.y + shift;
    const double z = p.z + shift;
    const glm::dvec3& size = pattern.brickSize;
    const double mortarX = mortar / size.x;
    const double mortarY = mortar / size.y;
    const double mortarZ = mortar / size.z;

    if (Fraction(y / size.y) <= mortarY) return 0.0;     // between courses
    const double course = Fraction((y / size.y) * 0.5);  // <= 0.5: odd course, else even
    const bool odd = course <= 0.5;
    if (odd && Fraction(x / size.x) <= mortarX) return 0.0;
    if (!odd && Fraction((x / size.x) + 0.5) <= mortarX) return 0.0;
    if (!odd && Fraction(z / size.z) <= mortarZ) return 0.0;
    if (odd && Fraction((z / size.z) + 0.5) <= mortarZ) return 0.0;
    return 1.0;
}

}  // namespace nsc::texture::patterns
