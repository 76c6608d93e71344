#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

double AngleAroundY(double x, double z, double len) {
    constexpr double kPi = 3.1415926535897932384626;
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    double theta;
    if (z == 0.0) {
        theta = x > 0 ? 0.0 : kPi;
    } else {
        theta = std::acos(x / len);
        if (z < 0.0) theta = kTwoPi - theta;
    }
    return theta;
}

glm::dvec3 ApplyWarp(const scene::Warp& warp, const glm::dvec3& p) {
    using Kind = scene::Warp::Kind;
    switch (warp.kind) {
        case Kind::Transform: {
            const glm::dmat4& m = warp.transform;
            return {m[0][0] * p.x + m[1][0] * p.y + m[2][0] * p.z + m[3][0],
                    m[0][1] * p.x + m[1][1] * p.y + m[2][1] * p.z + m[3][1],
                    m[0][2] * p.x + m[1][2] * p.y + m[2][2] * p.z + m[3][2]};
        }
        case Kind::Turbulence:
            return TurbulenceWarp(warp, p);
        case Kind::Repeat:
            return RepeatWarp(warp, p);
        case Kind::BlackHole:
            return BlackHoleWarp(warp, p);
        case Kind::Cylindrical:
            return CylindricalWarp(warp, p);
        case Kind::Spherical:
            return SphericalWarp(warp, p);
        case Kind::Toroidal:
            return ToroidalWarp(warp, p);
        case Kind::Planar:
            return PlanarWarp(warp, p);
        case Kind::Cubic:
            return CubicWarp(p);
    }
    return p;
}

}  // namespace nsc::texture::warps
