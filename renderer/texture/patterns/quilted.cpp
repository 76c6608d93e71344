// quilted: each unit cube's point, taken from the cube's centre, scaled by a cubic Bezier
// curve of its length (from 0 to 1 with control points control0 and control1, times
// 1.154700538, POV-Ray's rounded 2/sqrt(3)), and the mean of the scaled point's |coordinates|.
#include <cmath>

#include "renderer/texture/patterns/quilt.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double QuiltedValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    glm::dvec3 v{p.x - PovFloor(p.x) - 0.5, p.y - PovFloor(p.y) - 0.5, p.z - PovFloor(p.z) - 0.5};
    // POV-Ray keeps the control points in single precision.
    const double t =
        QuiltCubic(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z),
                   static_cast<float>(pattern.control0), static_cast<float>(pattern.control1));
    v *= t;
    return (std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z)) / 3.0;
}

}  // namespace nsc::texture::patterns
