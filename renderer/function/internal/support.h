// Pieces the internal functions' formulas share: POV-Ray's constants, its conversion to int, the
// clamp most algebraic
// surfaces apply, and the sweep of a plane curve that the "2d" functions offer.
#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <numbers>

namespace nsc::function::internal {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2 * std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180;

/// A double to int as POV-Ray's x86-64 build converts it (`(int)d`, the cvttsd2si instruction):
/// toward zero, and INT_MIN for NaN and anything beyond int's range (where C++ says nothing).
inline int TruncatedToInt(double d) {
    if (!(d > -2147483649.0 && d < 2147483648.0)) return INT_MIN;
    return static_cast<int>(d);
}

/// `strength * value` kept within [-limit, limit]. The algebraic surfaces scale their polynomial
/// by a "field strength" and clamp it to ±10 so an isosurface's gradient stays bounded. The
/// comparisons are POV-Ray's (max, then min, the value first): a NaN gives +limit.
inline double Clamped(double strength, double value, double limit = 10.0) {
    return std::min(limit, std::max(strength * value, -limit));
}

/// A point of the plane in which a "2d" function's curve lies.
struct CurvePoint {
    double x;
    double y;
};

/// The point (x, y) at which a plane-curve function evaluates its curve. `sor` holds its three
/// "surface of revolution" parameters: switch, offset, angle. With the switch off (<= 0) the
/// curve is extruded along z: (x, y) as given. With it on, the curve turns around the y axis:
/// x becomes the distance from the axis less the offset, and then the (x, y) plane is rotated
/// about the origin by the angle (degrees).
inline CurvePoint PlanePoint(const double* args, const double* sor) {
    CurvePoint p{args[0], args[1]};
    if (sor[0] > 0) {
        const double radial = std::sqrt(args[0] * args[0] + args[2] * args[2]) - sor[1];
        const double angle = sor[2] * kRadiansPerDegree;
        if (angle != 0) {
            p.x = radial * std::cos(angle) - args[1] * std::sin(angle);
            p.y = radial * std::sin(angle) + args[1] * std::cos(angle);
        } else {
            p.x = radial;
        }
    }
    return p;
}

}  // namespace nsc::function::internal
