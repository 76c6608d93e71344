// Closed shapes given by a distance-like value: an ellipsoid, a rounded box, a superellipsoid,
// a comma, and tubes whose radius is a polynomial in y.
#include <algorithm>
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

namespace {

// c0 + c1 y + c2 y² + c3 y³ + c4 y⁴ for the five coefficients at `c`.
double QuarticInY(double y, const double* c) {
    const double yy = y * y;
    return c[0] + c[1] * y + c[2] * yy + c[3] * yy * y + c[4] * yy * yy;
}

// How far `u` lies outside [-half, half] (0 inside), for one axis of f_rounded_box.
double Outside(double u, double half) {
    const double above = u < half ? 0 : u - half;
    const double below = u > -half ? 0 : -half - u;
    return std::max(below, above);
}

}  // namespace

// f_ellipsoid(a, b, c): |(ax, by, cz)|, 1 on the ellipsoid of semi-axes 1/a, 1/b, 1/c. (Not
// less 1: the isosurface's threshold places the surface.)
double Ellipsoid(const double* args, const Context&) {
    const double x = args[0], y = args[1], z = args[2];
    return std::sqrt(x * x * args[3] * args[3] + y * y * args[4] * args[4] +
                     z * z * args[5] * args[5]);
}

// f_rounded_box(corner radius r, half sizes sx, sy, sz): the distance from the box
// [-s + r, s - r] on each axis less r, so the surface is the box [-s, s] with corners rounded
// to r; POV-Ray subtracts a further 1e-6, and nsc does too.
double RoundedBox(const double* args, const Context&) {
    const double r = args[3];
    const double dx = Outside(args[0], args[4] - r);
    const double dy = Outside(args[1], args[5] - r);
    const double dz = Outside(args[2], args[6] - r);
    return -r + std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-6;
}

// f_superellipsoid(e, n): 1 - ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2), positive
// inside, as the superellipsoid object's east-west and north-south exponents shape it.
double Superellipsoid(const double* args, const Context&) {
    const double e = args[3], n = args[4];
    const double p = 2 / e, inverseN = 1 / n;
    const double xy = std::pow(std::fabs(args[0]), p) + std::pow(std::fabs(args[1]), p);
    return 1 - std::pow(std::pow(xy, e * inverseN) + std::pow(std::fabs(args[2]), 2 * inverseN),
                        n * .5);
}

// f_comma(scale s): a ball of radius s/2 at (s/2, 0, 0) joined to a tail that curls from it
// around the y axis, narrowing as it goes (half a torus whose tube shrinks with the angle, cut
// at z = 0). POV-Ray moves a point on the y axis to x = 0.0001 first, and nsc does too.
double Comma(const double* args, const Context&) {
    double x = args[0];
    const double y = args[1], z = args[2], s = args[3];
    if (x == 0 && z == 0) x = 0.0001;
    const double angle = std::atan2(z, x);
    const double ring = std::sqrt((x + s * 0.25) * (x + s * 0.25) + z * z);
    double tail =
        std::cos(angle * 0.5) * s * 0.5 - std::sqrt((ring - s * 0.75) * (ring - s * 0.75) + y * y);
    tail = std::min(z, tail);
    const double ball = s * 0.5 - std::sqrt((x - s * 0.5) * (x - s * 0.5) + z * z + y * y);
    return -std::max(tail, ball);
}

// f_poly4(c0, c1, c2, c3, c4): the distance from the y axis less the radius
// c0 + c1 y + c2 y² + c3 y³ + c4 y⁴, which is held at -5 or more.
double Poly4(const double* args, const Context&) {
    double radius = QuarticInY(args[1], args + 3);
    if (radius < -5.) radius = -5.;
    return -radius + std::sqrt(args[0] * args[0] + args[2] * args[2]);
}

// f_polytubes(count, c0, c1, c2, c3, c4): `count` tubes (truncated to an integer) around the
// y axis, tube i at angle 2πi/count from +z towards +x, at the distance given by the
// polynomial in y: the distance from the nearest tube's axis. With no tubes it is 10000. A
// count too large for an int counts as none, as the conversion POV-Ray makes turns it into a
// negative number on x86-64.
double Polytubes(const double* args, const Context&) {
    const double x = args[0], z = args[2];
    const double spread = QuarticInY(args[1], args + 4);
    const double countArg = args[3];
    int count = 0;
    if (countArg >= 1 && countArg < 2147483648.0) count = static_cast<int>(countArg);
    double nearest = -10000;  // the negated distance to the nearest tube so far
    for (int i = 0; i < count; ++i) {
        const double dx = x - spread * std::sin(2 * kPi / countArg * i);
        const double dz = z - spread * std::cos(2 * kPi / countArg * i);
        nearest = std::max(nearest, -std::sqrt(dx * dx + dz * dz));
    }
    return -nearest;
}

}  // namespace nsc::function::internal
