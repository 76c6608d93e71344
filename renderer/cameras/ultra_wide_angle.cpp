// The ultra-wide-angle camera: the image's x and y are angles, `angle` degrees across the
// width and angle times up/right across the height.
#include <cmath>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

bool UltraWideAngleRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (sx - 0.5) * f.angle * M_PI / 180.0;
    const double y0 = (0.5 - sy) * f.angle * f.aspectRatio * M_PI / 180.0;
    out.origin = f.location;
    out.direction =
        std::sin(x0) * f.right + std::sin(y0) * f.up + (std::cos(x0) * std::cos(y0)) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
