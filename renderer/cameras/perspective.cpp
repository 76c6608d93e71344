// The perspective (pinhole) camera: rays from the location through the image plane
// direction + x0 right + y0 up.
#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

bool PerspectiveRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = sx - 0.5, y0 = 0.5 - sy;
    out.origin = f.location;
    out.direction = f.direction + x0 * f.right + y0 * f.up;
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
