// cubic: six values for the six pyramids around the axes, +x 0, +y 1, +z 2, -x 3, -y 4, -z 5
// (a point on a boundary takes the first in that order).
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double CubicValue(const glm::dvec3& p) {
    const double ax = std::fabs(p.x), ay = std::fabs(p.y), az = std::fabs(p.z);
    if (p.x >= 0 && p.x >= ay && p.x >= az) return 0.0;
    if (p.y >= 0 && p.y >= ax && p.y >= az) return 1.0;
    if (p.z >= 0 && p.z >= ax && p.z >= ay) return 2.0;
    if (p.x < 0 && p.x <= -ay && p.x <= -az) return 3.0;
    if (p.y < 0 && p.y <= -ax && p.y <= -az) return 4.0;
    return 5.0;
}

}  // namespace nsc::texture::patterns
