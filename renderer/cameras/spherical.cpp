// The spherical camera: an equirectangular image, hAngle degrees of longitude across (around
// up) and vAngle degrees of latitude down (around right). The direction is turned about right
// by the latitude, then about up by the longitude.
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

namespace {
// `v` turned by `angle` radians about the axis `axis` (Rodrigues' formula, the rotation
// POV-Ray's axis-rotation transform makes; the axis is taken at unit length).
glm::dvec3 RotateAbout(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    const double len = glm::length(axis);
    if (!(len > 0)) return v;
    const glm::dvec3 k = axis / len;
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * glm::cross(k, v) + (1 - c) * glm::dot(k, v) * k;
}
}  // namespace

bool SphericalRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double y0 = (0.5 - sy) * f.vAngle * M_PI / 180.0;
    const double x0 = (sx - 0.5) * f.hAngle * M_PI / 180.0;
    out.origin = f.location;
    out.direction = RotateAbout(RotateAbout(f.direction, f.right, -y0), f.up, x0);
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
