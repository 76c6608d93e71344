// warp { cylindrical }: space rolled around the y axis, as a cylindrical image map: u the
// angle around y as a fraction of a turn (times the distance from the axis to the dist_exp),
// v the height, w the distance from the axis. The axis itself is left alone.
#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

glm::dvec3 CylindricalWarp(const scene::Warp& warp, const glm::dvec3& p) {
    const double len = std::sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0) return p;
    double u = AngleAroundY(p.x, p.z, len) / kTwoPi;
    if (warp.distExp == 1.0)
        u *= len;
    else if (warp.distExp != 0.0)
        u *= std::pow(len, warp.distExp);
    return Orient(warp.orientation, u, p.y, len);
}

}  // namespace nsc::texture::warps
