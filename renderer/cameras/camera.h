// Camera rays: POV-Ray 3.7's camera kinds (one file each in this folder, one table in
// camera.cpp), its camera normal and its focal blur (focal_blur.h).
//
// Design note. Image position (x, y) is in pixels, (0, 0) the top-left corner of the image, so
// the centre of pixel (i, j) is (i + 0.5, j + 0.5). A ray is made in POV-Ray's order: the
// kind's ray, then focal blur's shift of the eye across the lens (the ray still meets the same
// point at the focal distance), then the camera normal's tilt of the direction. Directions
// are unit length, so the ray parameter is the distance (the Z AOV).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/cameras/camera_kinds.h"
#include "renderer/math/ray.h"
#include "renderer/scene/description.h"

namespace nsc::render {

/// True when the camera rays are the straight projection a rasteriser draws: a perspective or
/// orthographic camera without a camera normal or focal blur. The seed map serves camera rays
/// of NURBS only then; otherwise the secondary method answers them (docs/methods.md).
bool CameraRaysProjectable(const scene::Camera& camera);

/// \brief The camera's rays for one image size. Built once per render; thread-safe after.
class CameraRays {
  public:
    CameraRays(const scene::Camera& camera, int width, int height);

    /// The ray through image position (x, y) in pixels; false where the camera has none
    /// (outside a fisheye's circle). `lens`, with focal blur, is the sample's point on the
    /// aperture in units of its diameter (within the disc of radius 0.5); null: the centre.
    bool Ray(double x, double y, const glm::dvec2* lens, math::Ray* ray) const;
    bool Ray(double x, double y, math::Ray* ray) const { return Ray(x, y, nullptr, ray); }

    const scene::Camera& Camera() const { return camera_; }
    bool FocalBlur() const { return focalBlur_; }

  private:
    const scene::Camera& camera_;
    int width_, height_;
    CameraFrame frame_;
    CameraRayFunction ray_;
    bool focalBlur_ = false;
    glm::dvec3 xPerp_{1, 0, 0}, yPerp_{0, 1, 0};  ///< the lens plane's axes
    double focalScale_ = 1;  ///< the focal distance in units of direction's length
};

/// One ray, for the tools that ask about single positions (probe, the accuracy reference,
/// tests): where the camera has no ray, the one along the camera's direction.
math::Ray GenerateCameraRay(const scene::Camera& camera, int width, int height, double x, double y);

}  // namespace nsc::render
