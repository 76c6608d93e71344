// quilted: each unit cube is a cushion; the normal is pushed along the offset from the cube's
// centre, by a cubic of the offset's length that control0 and control1 shape (POV-Ray's
// quilted normal, its quilt_cubic with POV-Ray's 1/sqrt(3/4) scale).
#include <cmath>

#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

namespace {

// POV-Ray's FLOOR(): floor, but an exact negative integer goes one lower.
double PovFloor(double x) {
    return x >= 0.0 ? std::floor(x) : 0.0 - std::floor(0.0 - x) - 1.0;
}

double QuiltCubic(double t, double control0, double control1) {
    constexpr double kInvSqrt34 = 1.154700538;
    const double it = 1.0 - t;
    const double itSquared = it * it;
    const double tSquared = t * t;
    const double tCubed = t * tSquared;
    return (tCubed + 3.0 * t * itSquared * control0 + 3.0 * tSquared * it * control1) * kInvSqrt34;
}

}  // namespace

void Quilted(const scene::Normal& normal, const glm::dvec3& p, int, glm::dvec3& n) {
    glm::dvec3 v{p.x - PovFloor(p.x) - 0.5, p.y - PovFloor(p.y) - 0.5, p.z - PovFloor(p.z) - 0.5};
    const double t =
        QuiltCubic(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z), normal.control0, normal.control1);
    v *= t;
    n += Single(normal.amount) * v;
}

}  // namespace nsc::texture::normals
