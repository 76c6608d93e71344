// The four cylinder cameras: one image axis is an angle around a cylinder's axis (`angle`
// degrees across), the other runs along the axis. Types 1 and 3 have the axis along up, 2
// and 4 along right; 1 and 2 look from the one location (rays fan out along the axis too), 3
// and 4 move the viewpoint along the axis (parallel along it, like an orthographic camera).
#include <cmath>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

bool Cylinder1Ray(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (sx - 0.5) * f.angle * M_PI / 180.0, y0 = (0.5 - sy) * f.aspectRatio;
    out.origin = f.location;
    out.direction = std::sin(x0) * f.right + y0 * f.up + std::cos(x0) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

bool Cylinder2Ray(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (sx - 0.5) * f.aspectRatio, y0 = (0.5 - sy) * f.angle * M_PI / 180.0;
    out.origin = f.location;
    out.direction = x0 * f.right + std::sin(y0) * f.up + std::cos(y0) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

bool Cylinder3Ray(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (sx - 0.5) * f.angle * M_PI / 180.0, y0 = (0.5 - sy) * f.aspectRatio;
    out.origin = f.location + y0 * f.up;
    out.direction = std::sin(x0) * f.right + std::cos(x0) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

bool Cylinder4Ray(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (sx - 0.5) * f.aspectRatio, y0 = (0.5 - sy) * f.angle * M_PI / 180.0;
    out.origin = f.location + x0 * f.right;
    out.direction = std::sin(y0) * f.up + std::cos(y0) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
