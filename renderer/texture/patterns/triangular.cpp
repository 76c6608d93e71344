// triangular: the x-z plane paved with equilateral triangles of unit side, six values around
// each vertex. The plane is folded into one 3 x sqrt(3) rectangle, then into half of it; the
// slopes from the unit cell's two lower corners say which triangle the point is in.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double TriangularValue(const glm::dvec3& p) {
    constexpr double kSqrt3 = 1.7320508075688772935274463415059;
    constexpr double kSqrt3Half = 0.86602540378443864676372317075294;
    double xs = p.x - 3.0 * std::floor(p.x / 3.0);
    double zs = p.z - kSqrt3 * std::floor(p.z / kSqrt3);
    const int a = static_cast<int>(std::floor(xs));
    xs -= a;
    const bool upper = zs >= kSqrt3Half;
    if (upper) zs = kSqrt3 - zs;  // mirror
    double value = 1.0;
    const double k = 1.0 - xs;
    if (xs != 0.0 && k != 0.0) {
        const bool left = zs / xs < kSqrt3;
        const bool right = zs / k < kSqrt3;
        // Both fail only exactly on the apex, where POV-Ray's value is undefined; 0 here.
        value = left && right ? 0.0 : right ? 1.0 : left ? 3.0 : 0.0;
    }
    const int mask = static_cast<int>(value);
    value = (mask & 1) ? std::fmod(value + 2.0 * a, 6.0) : std::fmod(6.0 + value - 2.0 * a, 6.0);
    if (upper) value = 5.0 - value;
    return value;
}

}  // namespace nsc::texture::patterns
