// warp { turbulence }: the point pushed by the vector turbulence times the turbulence vector,
// with the warp's own octaves, omega and lambda (the classic `turbulence` of a pattern is the
// same displacement, applied after every warp).
#include "renderer/texture/noise.h"
#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 TurbulenceWarp(const scene::Warp& warp, const glm::dvec3& p) {
    return p + VectorTurbulence(p, warp.octaves, warp.lambda, warp.omega) * warp.turbulence;
}

}  // namespace nsc::texture::warps
