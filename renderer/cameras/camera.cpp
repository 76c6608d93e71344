#include "renderer/cameras/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/texture/normal.h"

namespace nsc::render {

namespace {

using Kind = scene::Camera::Kind;

// One row per kind. POV-Ray takes the angle-based kinds' vectors at unit length (their
// lengths survive only in the aspect ratio); perspective, orthographic, panoramic and
// spherical keep them.
constexpr CameraKindRow kCameraKinds[] = {
    {Kind::Perspective, &PerspectiveRay, false, true},
    {Kind::Orthographic, &OrthographicRay, false, true},
    {Kind::Fisheye, &FisheyeRay, true, false},
    {Kind::UltraWideAngle, &UltraWideAngleRay, true, false},
    {Kind::Omnimax, &OmnimaxRay, true, false},
    {Kind::Panoramic, &PanoramicRay, false, false},
    {Kind::Cylinder1, &Cylinder1Ray, true, false},
    {Kind::Cylinder2, &Cylinder2Ray, true, false},
    {Kind::Cylinder3, &Cylinder3Ray, true, false},
    {Kind::Cylinder4, &Cylinder4Ray, true, false},
    {Kind::Spherical, &SphericalRay, false, false},
};

glm::dvec3 UnitOr(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double len = glm::length(v);
    return len > 0 && std::isfinite(len) ? v / len : fallback;
}

// POV-Ray's per-kind aspect ratio: what stretches the image's second axis.
double AspectRatioOf(Kind kind, double lengthRight, double lengthUp) {
    switch (kind) {
        case Kind::Cylinder1:
        case Kind::Cylinder3:
            return lengthUp;
        case Kind::Cylinder2:
        case Kind::Cylinder4:
            return lengthRight;
        case Kind::UltraWideAngle:
            return lengthRight > 0 ? lengthUp / lengthRight : 1.0;
        default:
            return lengthUp > 0 ? lengthRight / lengthUp : 1.0;
    }
}

}  // namespace

std::span<const CameraKindRow> CameraKindTable() {
    return kCameraKinds;
}

const CameraKindRow& CameraKindOf(Kind kind) {
    for (const CameraKindRow& row : kCameraKinds)
        if (row.kind == kind) return row;
    return kCameraKinds[0];
}

bool CameraRaysProjectable(const scene::Camera& camera) {
    const bool blur = camera.aperture != 0 && camera.blurSamples > 0;
    return CameraKindOf(camera.kind).projectable && !camera.normal && !blur;
}

CameraRays::CameraRays(const scene::Camera& camera, int width, int height)
    : camera_(camera), width_(std::max(1, width)), height_(std::max(1, height)) {
    const CameraKindRow& row = CameraKindOf(camera.kind);
    ray_ = row.ray;
    frame_.location = camera.location;
    frame_.lengthRight = glm::length(camera.right);
    frame_.lengthUp = glm::length(camera.up);
    frame_.aspectRatio = AspectRatioOf(camera.kind, frame_.lengthRight, frame_.lengthUp);
    frame_.angle = camera.angle;
    frame_.hAngle = camera.hAngle;
    frame_.vAngle = camera.vAngle;
    if (row.normalise) {
        frame_.direction = UnitOr(camera.direction, {0, 0, 1});
        frame_.right = UnitOr(camera.right, {1, 0, 0});
        frame_.up = UnitOr(camera.up, {0, 1, 0});
    } else {
        frame_.direction = camera.direction;
        frame_.right = camera.right;
        frame_.up = camera.up;
    }
    focalBlur_ = camera.aperture != 0 && camera.blurSamples > 0;
    if (focalBlur_) {
        // The lens plane: across the direction of view, as POV-Ray's crosshair on the film.
        xPerp_ = UnitOr(glm::cross(camera.up, camera.direction), {1, 0, 0});
        yPerp_ = UnitOr(glm::cross(camera.direction, xPerp_), {0, 1, 0});
        const double len = glm::length(camera.direction);
        focalScale_ = len > 0 ? camera.focalDistance / len : camera.focalDistance;
    }
}

bool CameraRays::Ray(double x, double y, const glm::dvec2* lens, math::Ray* ray) const {
    CameraSample s;
    if (!ray_(frame_, x / width_, y / height_, s)) return false;
    if (focalBlur_ && lens) {
        // The eye moves across the aperture; the direction turns the other way so that the
        // ray still meets the point at the focal distance.
        const double r = camera_.aperture * 0.5;
        const glm::dvec3 deflection = xPerp_ * (r * lens->x) - yPerp_ * (r * lens->y);
        s.origin += deflection;
        s.direction = UnitOr(s.direction * focalScale_ - deflection, s.direction);
    }
    if (camera_.normal) {
        texture::TexturePoint at;
        at.world = glm::dvec3(s.normalPoint, 0.0);
        const glm::dvec3 d = UnitOr(s.direction, {0, 0, 1});
        at.normal = d;
        at.rayDirection = d;
        s.direction = texture::PerturbNormal(*camera_.normal, at, d);
    }
    ray->origin = s.origin;
    ray->direction = UnitOr(s.direction, {0, 0, 1});
    return std::isfinite(ray->origin.x) && std::isfinite(ray->origin.y) &&
           std::isfinite(ray->origin.z) && std::isfinite(ray->direction.x) &&
           std::isfinite(ray->direction.y) && std::isfinite(ray->direction.z);
}

math::Ray GenerateCameraRay(const scene::Camera& camera, int width, int height, double x,
                            double y) {
    math::Ray ray;
    if (CameraRays(camera, width, height).Ray(x, y, &ray)) return ray;
    ray.origin = camera.location;
    ray.direction = UnitOr(camera.direction, {0, 0, 1});
    return ray;
}

}  // namespace nsc::render
