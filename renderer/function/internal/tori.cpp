// The torus and its relatives. f_torus is a distance; the others are quartics scaled by the
// field strength (their first extra parameter) and clamped to [-10, 10] like the algebraic
// surfaces. R is the major radius, r the minor one.
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

// f_torus(R, r): the distance from the circle of radius R around the y axis, less r.
double Torus(const double* args, const Context&) {
    const double x = args[0], y = args[1], z = args[2];
    const double ring = std::sqrt(x * x + z * z) - args[3];
    return std::sqrt(ring * ring + y * y) - args[4];
}

// f_torus2(strength, R, r): the torus around the y axis as a quartic,
// (x² + y² + z²)² - 2(R² + r²)(x² + z²) + 2(R² - r²)y² + (R² - r²)² = 0.
double Torus2(const double* args, const Context&) {
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const double RR = args[4] * args[4], rr = args[5] * args[5];
    return Clamped(args[3], -(xx * xx + yy * yy + zz * zz + 2 * xx * yy + 2 * xx * zz +
                              2 * yy * zz - 2 * (RR + rr) * xx + 2 * (RR - rr) * yy -
                              2 * (RR + rr) * zz + (RR - rr) * (RR - rr)));
}

// f_hyperbolic_torus(strength, R, r): the torus quartic with z² taken negative: tubes that
// come closest (R apart, r thick) at the origin and spread along z.
double HyperbolicTorus(const double* args, const Context&) {
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const double RR = args[4] * args[4], rr = args[5] * args[5];
    return Clamped(args[3], -(xx * xx + 2 * xx * yy - 2 * xx * zz - 2 * (RR + rr) * xx + yy * yy -
                              2 * yy * zz + 2 * (RR - rr) * yy + zz * zz + 2 * (RR + rr) * zz +
                              (RR - rr) * (RR - rr)));
}

// f_parabolic_torus(strength, R, r): the torus quartic with z² replaced by z.
double ParabolicTorus(const double* args, const Context&) {
    const double z = args[2];
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = z * z;
    const double RR = args[4] * args[4], rr = args[5] * args[5];
    return Clamped(args[3],
                   -(xx * xx + 2 * xx * yy - 2 * xx * z - (RR + rr) * xx + yy * yy - 2 * yy * z +
                     (RR - rr) * yy + zz + (RR + rr) * z + (RR - rr) * (RR - rr)));
}

// f_dupin_cyclid(strength, R, r, dx, dy, inversion radius k): the torus of radii R and r,
// displaced by (dx, dy), inverted in the sphere of radius k about the origin.
double DupinCyclid(const double* args, const Context&) {
    const double x = args[0], y = args[1];
    const double xx = x * x, yy = y * y, zz = args[2] * args[2];
    const double R = args[4], r = args[5], dx = args[6], dy = args[7], k = args[8];
    const double kk = k * k;
    const double rr = r * r, dyy = dy * dy;
    const double p1 = rr - dyy - (dx + R) * (dx + R);
    const double p2 = rr - dyy - (dx - R) * (dx - R);
    const double dxx = dx * dx, RR = R * R;
    const double poly =
        p1 * p2 * (xx * xx + yy * yy + zz * zz) + 2 * (p1 * p2 * (xx * yy + xx * zz + yy * zz)) +
        2 * kk * ((-dyy - dxx + rr + RR) * (2 * x * dx + 2 * y * dy - kk) - 4 * dy * rr * y) *
            (xx + yy + zz) +
        4 * kk * kk * (dx * x + dy * y) * (-kk + dy * y + dx * x) + 4 * kk * kk * RR * yy +
        kk * kk * kk * kk;
    return Clamped(args[3], -poly);
}

// f_torus_gumdrop(strength): 4(x⁴ + (y² + z²)²) + 17x²(y² + z²) - 20(x² + y² + z²) + 17 = 0.
double TorusGumdrop(const double* args, const Context&) {
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    return Clamped(args[3], -(4 * (xx * xx + (yy + zz) * (yy + zz)) + 17 * xx * (yy + zz) -
                              20 * (xx + yy + zz) + 17));
}

// f_ovals_of_cassini(strength, R, filling f, thickness t):
// (x² + y² + z² + R²)² = tR²(x² + z²) + f².
double OvalsOfCassini(const double* args, const Context&) {
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const double R = args[4], f = args[5], t = args[6];
    const double q = xx + yy + zz + R * R;
    return Clamped(args[3], -(q * q - t * R * R * (xx + zz) - f * f));
}

}  // namespace nsc::function::internal
