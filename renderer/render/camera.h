// Camera rays exactly as renderer/scene/description.h documents them.
//
// Design note. Image position (x, y) is in pixels, (0, 0) the top-left corner of the image, so
// the centre of pixel (i, j) is (i + 0.5, j + 0.5). Perspective rays leave the location;
// orthographic rays leave the image plane and keep the direction. Directions are unit length,
// so the ray parameter is the distance (the Z AOV).
#pragma once

#include "renderer/math/ray.h"
#include "renderer/scene/description.h"

namespace nsc::render {

math::Ray GenerateCameraRay(const scene::Camera& camera, int width, int height, double x, double y);

}  // namespace nsc::render
