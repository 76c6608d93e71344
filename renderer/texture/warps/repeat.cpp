// warp { repeat }: space cut into slabs of the width along one axis, each slab showing the
// first one, moved by the offset times the slab's number; the odd slabs mirrored on the flip
// axes (a flip of the repeat axis itself mirrors within the slab).
#include <cmath>

#include "renderer/texture/warps/warps.h"

namespace nsc::texture::warps {

glm::dvec3 RepeatWarp(const scene::Warp& warp, const glm::dvec3& p) {
    const int axis = warp.axis;
    // POV-Ray keeps the width and the slab number in single precision, and multiplies them so.
    const float width = static_cast<float>(warp.width);
    const auto block = static_cast<float>(std::floor(p[axis] / width));
    glm::dvec3 r = p;
    r[axis] = p[axis] - block * width;
    if (static_cast<int>(block) & 1) {
        r *= warp.flip;
        if (warp.flip[axis] < 0) r[axis] = width + r[axis];
    }
    return r + static_cast<double>(block) * warp.offset;
}

}  // namespace nsc::texture::warps
