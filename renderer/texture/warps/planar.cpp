// warp { planar }: every point projected onto the x-y plane at the given distance (z replaced
// by the offset), turned to the orientation.
#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 PlanarWarp(const scene::Warp& warp, const glm::dvec3& p) {
    return Orient(warp.orientation, p.x, p.y, warp.planeOffset);
}

}  // namespace nsc::texture::warps
