// The orthographic camera: parallel rays along direction, leaving the image plane at
// location + x0 right + y0 up.
#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

bool OrthographicRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = sx - 0.5, y0 = 0.5 - sy;
    out.origin = f.location + x0 * f.right + y0 * f.up;
    out.direction = f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
