#include "renderer/methods/seedmap/camera_projection.h"

#include <cmath>

#include <glm/matrix.hpp>

namespace nsc::render {

CameraProjection::CameraProjection(const scene::Camera& camera)
    : location_(camera.location),
      direction_(camera.direction),
      right_(camera.right),
      up_(camera.up),
      ortho_(camera.kind == scene::Camera::Kind::Orthographic) {
    glm::dmat3 m(right_, up_, direction_);  // columns
    double det = glm::determinant(m);
    double scale = glm::length(right_) * glm::length(up_) * glm::length(direction_);
    valid_ = std::isfinite(det) && scale > 0 && std::abs(det) > 1e-12 * scale;
    if (valid_) cameraFromWorld_ = glm::inverse(m);
}

glm::dvec4 CameraProjection::ClipOf(const glm::dvec3& q, double zNear, double zFar) const {
    if (ortho_) {
        double z = (2 * q.z - zNear - zFar) / (zFar - zNear);
        return {2 * q.x, 2 * q.y, z, 1.0};
    }
    // ndc.z = A + B / w with A + B/n = -1, A + B/f = 1.
    double a = (zFar + zNear) / (zFar - zNear), b = 2 * zNear * zFar / (zNear - zFar);
    return {2 * q.x, 2 * q.y, a * q.z + b, q.z};
}

WorldRay CameraProjection::RayThrough(double x, double y, int width, int height) const {
    double sx = x / width, sy = y / height;
    glm::dvec3 offset = (sx - 0.5) * right_ + (0.5 - sy) * up_;
    WorldRay ray;
    if (ortho_) {
        ray.origin = location_ + offset;
        ray.direction = direction_;
    } else {
        ray.origin = location_;
        ray.direction = direction_ + offset;
    }
    return ray;
}

}  // namespace nsc::render
