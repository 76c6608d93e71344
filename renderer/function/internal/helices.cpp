// Shapes that wind around the y axis: a torus wrapped in a helical winding, helices of tubes,
// and a flat spiral. Their angles come from atan2, and POV-Ray moves a point on the y axis
// (x = z = 0, where atan2 has no angle) to a tiny x first; nsc does the same.
#include <algorithm>
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

namespace {

// The size of a tube's cross-section at (u, v) in the cross-section's plane, for the
// cross-section types f_helix1, f_helix2 and f_spiral share: 1 a circle, 0 a square, any other
// n the superellipse (|u|^(2/n) + |v|^(2/n))^(n/2) (2 a diamond, below 1 a rounded square).
// (Type 1 is handled by each caller, which computes its circle its own way.)
double SuperellipseSize(double u, double v, double type) {
    if (type == 0) return std::max(std::fabs(u), std::fabs(v));
    const double exponent = 2. / type;
    return std::pow(std::pow(std::fabs(u), exponent) + std::pow(std::fabs(v), exponent), type * .5);
}

}  // namespace

// f_helical_torus(R, windings n, twist, winding fatness a, threshold t, minor offset m,
// fatness b, groove period, groove amplitude, groove phase): a torus of major radius R about
// the y axis, with n winding loops around its tube that twist by `twist` loops per turn, and
// grooves along them.
double HelicalTorus(const double* args, const Context&) {
    double x = args[0];
    const double y = args[1], z = args[2];
    const double R = args[3], n = args[4], twist = args[5], fatness = args[6];
    const double threshold = args[7], minor = args[8], fatness2 = args[9];
    const double groovePeriod = args[10], grooveAmplitude = args[11], groovePhase = args[12];

    const double axial = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0) x = 0.000001;
    const double longitude = std::atan2(x, z);           // around the y axis
    const double aroundTube = std::atan2(axial - R, y);  // around the torus's core circle
    const double fromCore = std::sqrt((axial - R) * (axial - R) + y * y);
    double winding = std::fmod(longitude * n + aroundTube * twist, kTwoPi);
    if (winding < 0) winding += kTwoPi;
    const double grooveAngle = std::atan2((winding - kPi) * grooveAmplitude, fromCore - minor);
    const double radius =
        std::cos(grooveAngle * groovePeriod + longitude * groovePhase) * fatness + threshold;
    const double inner = threshold + minor - R - axial;
    winding -= kPi;
    const double tube =
        radius -
        std::min(std::sqrt((fromCore - minor) * (fromCore - minor) + winding * winding * fatness2),
                 fromCore + minor);
    return -std::max(inner, tube);
}

// f_helix1(count, period, minor radius r, major radius R, shape, cross-section, rotation): count
// tubes of cross-section r winding at radius R around the y axis, period turns per unit of y
// (in radians: y * period is the angle). shape > 1 stretches the cross-section along y; the
// cross-section type is SuperellipseSize's, rotated by `rotation` degrees unless it is a circle.
double Helix1(const double* args, const Context&) {
    double x = args[0];
    const double y = args[1], z = args[2];
    const double count = args[3], period = args[4], minor = args[5], major = args[6];
    const double shape = args[7], type = args[8], rotation = args[9];

    const double axial = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0) x = 0.000001;
    double phase = std::fmod(std::atan2(z, x) * count + y * period * count, kTwoPi);
    if (phase < 0) phase += kTwoPi;
    // The point in the tube's cross-section: u across the radius, v along the winding.
    double v = (phase - kPi) / shape / (period * count);
    double u = axial - major;
    double size;
    if (type == 1) {
        size = std::sqrt(u * u + v * v);
    } else {
        if (rotation != 0) {
            const double c = std::cos(rotation * kRadiansPerDegree);
            const double s = std::sin(rotation * kRadiansPerDegree);
            const double turned = u * c - v * s;
            v = u * s + v * c;
            u = turned;
        }
        size = SuperellipseSize(u, v, type);
    }
    return -minor + std::min(major + axial, size);
}

// f_helix2(unused, period, minor radius r, major radius R, unused, cross-section, rotation): one
// tube whose centre circles the y axis at radius R, turning `period` radians per unit of y; for
// tubes thicker than their winding (r > R), where f_helix1 fails. POV-Ray ignores the rotation
// parameter here (functions.inc documents it), and so does nsc.
double Helix2(const double* args, const Context&) {
    const double y = args[1];
    const double period = args[4], minor = args[5], major = args[6], type = args[8];
    const double angle = y * period;
    const double c = std::cos(angle), s = std::sin(angle);
    const double dx = args[0] - major * c, dz = args[2] - major * s;
    const double u = dx * c + dz * s;
    const double v = -dx * s + dz * c;
    if (type == 1) return std::sqrt(u * u + v * v) - minor;
    return SuperellipseSize(u, v, type) - minor;
}

// f_spiral(spacing, thickness, size, unused, unused, cross-section): an Archimedean spiral in the
// (x, z) plane, `spacing` further out at each turn, its arms of cross-section `thickness`,
// inside a sphere of radius `size`. The cross-section type is SuperellipseSize's, with the
// exponents written as POV-Ray writes them (1/(2/n) for n/2).
double Spiral(const double* args, const Context&) {
    double x = args[0];
    const double y = args[1], z = args[2];
    const double spacing = args[3], thickness = args[4], size = args[5], type = args[8];

    double axial = std::sqrt(x * x + z * z);
    if (x == 0 && z == 0) x = 0.000001;
    axial = axial + spacing * std::atan2(z, x) / kTwoPi;
    double across = std::fmod(axial, spacing) - spacing * 0.5;  // from the arm's centre
    if (type == 1) {
        across = std::sqrt(across * across + y * y);
    } else if (type != 0) {
        const double exponent = 2 / type;
        across = std::pow(std::pow(std::fabs(across), exponent) + std::pow(std::fabs(y), exponent),
                          1. / exponent);
    } else {
        across = std::max(std::fabs(across), std::fabs(y));
    }
    const double r = std::sqrt(x * x + y * y + z * z);
    return -std::min(size - r, thickness - std::min(across, r));
}

}  // namespace nsc::function::internal
