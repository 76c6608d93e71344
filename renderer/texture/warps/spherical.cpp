// warp { spherical }: space wrapped around the origin, as a spherical image map: u the
// longitude and v the latitude as fractions (times the distance to the dist_exp), w the
// distance. The origin itself is left alone.
#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

glm::dvec3 SphericalWarp(const scene::Warp& warp, const glm::dvec3& p) {
    constexpr double kPi = 3.1415926535897932384626;
    const double dist = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (dist == 0.0) return p;
    const double x = p.x / dist, y = p.y / dist, z = p.z / dist;
    double v = 0.5 + std::asin(y) / kPi;
    const double len = std::sqrt(x * x + z * z);
    double u = len == 0.0 ? 0.0 : AngleAroundY(x, z, len) / kTwoPi;  // any u at the poles
    if (warp.distExp == 1.0) {
        u *= dist;
        v *= dist;
    } else if (warp.distExp != 0.0) {
        u *= std::pow(dist, warp.distExp);
        v *= std::pow(dist, warp.distExp);
    }
    return Orient(warp.orientation, u, v, dist);
}

}  // namespace nsc::texture::warps
