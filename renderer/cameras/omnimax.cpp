// The omnimax camera: the 180-degree fisheye of an OMNIMAX dome projector, its projection
// axis tilted so the disc is cut at the bottom of a wide image; the angle from the axis is
// POV-Ray's odd polynomial of the radius, and nothing below 45 degrees under the axis is seen.
#include <cmath>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

namespace {
// The aspect ratio of the OMNIMAX frame, beyond which the disc is widened instead.
constexpr double kOmnimaxAspect = 1.283458;
}  // namespace

bool OmnimaxRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    double x0 = 2 * sx - 1, y0 = 1 - 2 * sy;
    const double aspect = f.aspectRatio;
    if (aspect > 1.0) {
        if (aspect > kOmnimaxAspect) {
            x0 *= aspect / kOmnimaxAspect;
            y0 = (y0 - 1.0) / kOmnimaxAspect + 1.0;
        } else {
            y0 = (y0 - 1.0) / aspect + 1.0;
        }
    } else {
        y0 /= aspect;
    }
    const double rad = std::sqrt(x0 * x0 + y0 * y0);
    if (rad > 1.0) return false;
    const double phi = rad == 0 ? 0.0 : x0 < 0 ? M_PI - std::asin(y0 / rad) : std::asin(y0 / rad);
    const double r2 = rad * rad;
    const double theta = rad * (1.411269 - 0.09439 * r2 + 0.25674 * r2 * r2);
    const double cp = std::cos(phi), sp = std::sin(phi), ct = std::cos(theta), st = std::sin(theta);
    if (sp * st < std::tan(135.0 * M_PI / 180.0) * ct) return false;
    out.origin = f.location;
    out.direction = (cp * st) * f.right + (sp * st) * f.up + ct * f.direction;
    out.normalPoint = {phi, theta};
    return true;
}

}  // namespace nsc::render
