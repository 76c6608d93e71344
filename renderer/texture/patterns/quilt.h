// The two formulas the quilted pattern and the quilted normal share (POV-Ray's FLOOR and its
// quilt_cubic), so the normal tilts by exactly the cushion the pattern's value describes.
#pragma once

#include <cmath>

namespace nsc::texture::patterns {

/// POV-Ray's FLOOR: floor for positives, and one below the truncation for negatives (so an
/// exact negative integer -n gives -n - 1).
inline double PovFloor(double x) {
    return x >= 0.0 ? std::floor(x) : (0.0 - std::floor(0.0 - x) - 1.0);
}

/// The cubic Bezier curve from 0 to 1 with control points p1 and p2 at t, times 1.154700538
/// (POV-Ray's rounded 2/sqrt(3)).
inline double QuiltCubic(double t, double p1, double p2) {
    constexpr double kInvSqrt3Quarter = 1.154700538;
    const double it = 1 - t;
    const double itSquared = it * it;
    const double tSquared = t * t;
    const double tCubed = t * tSquared;
    return (tCubed + 3.0 * t * itSquared * p1 + 3.0 * tSquared * it * p2) * kInvSqrt3Quarter;
}

}  // namespace nsc::texture::patterns
