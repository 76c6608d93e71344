// warp { cubic }: the faces of an origin-centred cube unfolded onto the x-y plane as a
// uv-mapped box lays them out (a cross of six squares of 1/4 by 1/3), z the distance along
// the face's axis.
#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 CubicWarp(const glm::dvec3& p) {
    double x = p.x, y = p.y, z = p.z;
    const double ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
    constexpr double kThird = 1.0 / 3.0;
    if (x >= 0 && x >= ay && x >= az)
        return {0.75 - 0.25 * (z / x + 1.0) / 2.0, kThird + kThird * (y / x + 1.0) / 2.0, x};
    if (y >= 0 && y >= ax && y >= az)
        return {0.25 + 0.25 * (x / y + 1.0) / 2.0, 1.0 - kThird * (z / y + 1.0) / 2.0, y};
    if (z >= 0 && z >= ax && z >= ay)
        return {0.25 + 0.25 * (x / z + 1.0) / 2.0, kThird + kThird * (y / z + 1.0) / 2.0, z};
    if (x < 0 && x <= -ay && x <= -az) {
        x = -x;
        return {0.25 * (z / x + 1.0) / 2.0, kThird + kThird * (y / x + 1.0) / 2.0, x};
    }
    if (y < 0 && y <= -ax && y <= -az) {
        y = -y;
        return {0.25 + 0.25 * (x / y + 1.0) / 2.0, kThird * (z / y + 1.0) / 2.0, y};
    }
    z = -z;
    return {1.0 - 0.25 * (x / z + 1.0) / 2.0, kThird + kThird * (y / z + 1.0) / 2.0, z};
}

}  // namespace nsc::texture::warps
