// The camera as a projection: world points to image positions, consistent with ray generation.
//
// Design note. A seed is only useful if it lies under its pixel's ray, so the seed map's
// projection is derived from the very convention that generates camera rays (scene/description.h):
// a perspective ray through normalised image coordinates (sx, sy) has direction
// D + (sx-0.5) R + (0.5-sy) U from the location L. Writing P - L = M q with M = [R U D] gives the
// camera coordinates q = M^-1 (P - L); then sx - 0.5 = q.x / q.z, 0.5 - sy = q.y / q.z, and q.z is
// the depth in units of |D|. Orthographic: P - L = q.x R + q.y U + q.z D. No orthogonality or
// handedness is assumed (POV-Ray's camera is left-handed and `right` may be skewed).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/methods/nurbs_method.h"
#include "renderer/scene/description.h"

namespace nsc::render {

class CameraProjection {
  public:
    CameraProjection() = default;
    explicit CameraProjection(const scene::Camera& camera);

    /// False when right, up and direction are linearly dependent (no image can be formed).
    bool Valid() const { return valid_; }
    bool Orthographic() const { return ortho_; }

    /// Camera coordinates q of a world point (see the design note).
    glm::dvec3 ToCamera(const glm::dvec3& world) const {
        return cameraFromWorld_ * (world - location_);
    }

    /// Image position (continuous pixels, (0,0) the top-left corner) of camera coordinates q;
    /// q.z must be > 0 for a perspective camera.
    glm::dvec2 ImageOf(const glm::dvec3& q, int width, int height) const {
        double a = ortho_ ? q.x : q.x / q.z, b = ortho_ ? q.y : q.y / q.z;
        return {(a + 0.5) * width, (0.5 - b) * height};
    }

    /// OpenGL clip coordinates of camera coordinates q, with depth mapped from [zNear, zFar]
    /// to [-1, 1] (perspective-correct interpolation follows from w = q.z).
    glm::dvec4 ClipOf(const glm::dvec3& q, double zNear, double zFar) const;

    /// The camera ray through image position (x, y) in pixels, as scene/description.h defines it.
    WorldRay RayThrough(double x, double y, int width, int height) const;

    const glm::dvec3& Location() const { return location_; }

  private:
    glm::dvec3 location_{0}, direction_{0, 0, 1}, right_{1, 0, 0}, up_{0, 1, 0};
    glm::dmat3 cameraFromWorld_{1.0};
    bool ortho_ = false, valid_ = false;
};

}  // namespace nsc::render
