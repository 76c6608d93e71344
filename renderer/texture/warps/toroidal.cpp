// warp { toroidal }: space wrapped around a torus of the major radius about the y axis, as a
// torus image map: u the angle around y, v the angle around the tube, both as fractions
// (times the distance from the tube's centre line to the dist_exp), w that distance. The y
// axis itself is left alone.
#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 ToroidalWarp(const scene::Warp& warp, const glm::dvec3& p) {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    const double y = p.y;
    double len = std::sqrt(p.x * p.x + p.z * p.z);
    if (len == 0.0) return p;
    // POV-Ray negates the angle and divides it by -2π: the same fraction of a turn.
    double u = 0.0 - AngleAroundY(p.x, p.z, len);
    const double x = len - warp.majorRadius;
    len = std::sqrt(x * x + y * y);
    double v = std::acos(-x / len);
    if (y > 0.0) v = kTwoPi - v;
    u /= -kTwoPi;
    v /= kTwoPi;
    if (warp.distExp == 1.0) {
        u *= len;
        v *= len;
    } else if (warp.distExp != 0.0) {
        u *= std::pow(len, warp.distExp);
        v *= std::pow(len, warp.distExp);
    }
    return Orient(warp.orientation, u, v, len);
}

}  // namespace nsc::texture::warps
