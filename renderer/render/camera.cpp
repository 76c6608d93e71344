#include "renderer/render/camera.h"

namespace nsc::render {

math::Ray GenerateCameraRay(const scene::Camera& camera, int width, int height, double x,
                            double y) {
    double sx = x / width, sy = y / height;
    glm::dvec3 offset = (sx - 0.5) * camera.right + (0.5 - sy) * camera.up;
    math::Ray ray;
    if (camera.kind == scene::Camera::Kind::Orthographic) {
        ray.origin = camera.location + offset;
        ray.direction = camera.direction;
    } else {
        ray.origin = camera.location;
        ray.direction = camera.direction + offset;
    }
    double len = glm::length(ray.direction);
    ray.direction = len > 0 ? ray.direction / len : glm::dvec3(0, 0, 1);
    return ray;
}

}  // namespace nsc::render
