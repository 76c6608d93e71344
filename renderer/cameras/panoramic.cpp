// The panoramic camera (Graphics Gems III): a cylindrical projection, 180 degrees across the
// width around up, the height the tangent of -90..90 degrees (a vertical line stays straight).
#include <cmath>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

namespace {
// POV-Ray's EPSILON and BOUND_HUGE: at the poles the tangent is replaced by a huge value.
constexpr double kPoleEpsilon = 1e-10;
constexpr double kHuge = 2.0e10;
}  // namespace

bool PanoramicRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (1.0 - sx) * M_PI;
    const double y0 = M_PI_2 * (1 - 2 * sy);
    const double ty =
        std::fabs(M_PI_2 - std::fabs(y0)) < kPoleEpsilon ? (y0 > 0 ? kHuge : -kHuge) : std::tan(y0);
    out.origin = f.location;
    out.direction = std::cos(x0) * f.right + ty * f.up + std::sin(x0) * f.direction;
    out.normalPoint = {x0, y0};
    return true;
}

}  // namespace nsc::render
