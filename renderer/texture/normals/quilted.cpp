// quilted: each unit cube is a cushion; the normal is pushed along the offset from the cube's
// centre, by a cubic of the offset's length that control0 and control1 shape (POV-Ray's
// quilted normal, its quilt_cubic with POV-Ray's 1/sqrt(3/4) scale).
#include <cmath>

#include "renderer/texture/normals/normals.h"
#include "renderer/texture/patterns/quilt.h"

namespace nsc::texture::normals {

using patterns::PovFloor;
using patterns::QuiltCubic;

void Quilted(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise&, glm::dvec3& n) {
    glm::dvec3 v{p.x - PovFloor(p.x) - 0.5, p.y - PovFloor(p.y) - 0.5, p.z - PovFloor(p.z) - 0.5};
    const double t =
        QuiltCubic(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z), normal.control0, normal.control1);
    v *= t;
    n += Single(normal.amount) * v;
}

}  // namespace nsc::texture::normals
