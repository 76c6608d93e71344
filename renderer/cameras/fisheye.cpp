// The fisheye camera: the image is a disc of directions, its radius the half viewing angle
// (equidistant: the angle from the axis grows linearly with the distance from the centre).
// The disc spans right's and up's lengths, so a square image needs right and up of one length
// to show a circle; outside it there is no ray.
#include <cmath>

#include "renderer/cameras/camera_kinds.h"

namespace nsc::render {

bool FisheyeRay(const CameraFrame& f, double sx, double sy, CameraSample& out) {
    const double x0 = (2 * sx - 1) * f.lengthRight, y0 = (1 - 2 * sy) * f.lengthUp;
    const double rad = std::sqrt(x0 * x0 + y0 * y0);
    if (rad > 1.0) return false;
    // The polar angle, in POV-Ray's form (asin, mirrored for the left half).
    const double phi = rad == 0 ? 0.0 : x0 < 0 ? M_PI - std::asin(y0 / rad) : std::asin(y0 / rad);
    const double theta = rad * f.angle * M_PI / 360.0;
    const double st = std::sin(theta);
    out.origin = f.location;
    out.direction = (std::cos(phi) * st) * f.right + (std::sin(phi) * st) * f.up +
                    std::cos(theta) * f.direction;
    out.normalPoint = {phi, theta};
    return true;
}

}  // namespace nsc::render
