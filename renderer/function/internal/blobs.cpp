// Fields built from bumps around points or axes: blob components, Gaussian ellipsoids, and the
// probability density of an orbital. Those with a threshold t return t - (field); without one,
// the negated field. The solid is where the value is negative.
#include <algorithm>
#include <cmath>

#include "renderer/function/internal/families.h"

namespace nsc::function::internal {

namespace {

// The three Gaussians stretched along one axis each (x, y, z in turn), of eccentricity e and
// inverse size k: exp(-k(e x² + e y² + z²)) and its two rotations.
struct AxisGaussians {
    AxisGaussians(const double* args, double e, double k) {
        const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
        alongZ = std::exp(-(xx * e + yy * e + zz) * k);
        alongY = std::exp(-(xx * e + yy + zz * e) * k);
        alongX = std::exp(-(xx + yy * e + zz * e) * k);
    }
    double alongZ, alongY, alongX;
};

}  // namespace

// f_blob(separation, strength 1, inverse radius 1, strength 2, inverse radius 2): two blob
// components (strength (1 - (d/radius)²)², zero beyond the radius) at x = -separation/2 and
// x = +separation/2.
double Blob(const double* args, const Context&) {
    const double x = args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const double half = args[3] * 0.5;
    double near1 = ((x + half) * (x + half) + yy + zz) * args[5] * args[5];
    if (near1 > 1.) near1 = 1.;
    double near2 = ((x - half) * (x - half) + yy + zz) * args[7] * args[7];
    if (near2 > 1.) near2 = 1.;
    return -(args[4] * (1. - near1) * (1. - near1) + args[6] * (1. - near2) * (1. - near2));
}

// f_blob2(separation, inverse size k, strength s, threshold t): Gaussians at the origin and at
// x = separation, t - s(exp(-k d₁²) + exp(-k d₂²)).
double Blob2(const double* args, const Context&) {
    const double x = args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const double sep = args[3], k = args[4];
    const double field =
        std::exp(-(x * x + yy + zz) * k) + std::exp(-((x - sep) * (x - sep) + yy + zz) * k);
    return args[6] - field * args[5];
}

// f_cross_ellipsoids(eccentricity, inverse size, diameter, threshold): the union of the three
// ellipsoids, through the largest of their Gaussians.
double CrossEllipsoids(const double* args, const Context&) {
    const AxisGaussians g(args, args[3], args[4]);
    const double field = std::max(std::max(g.alongZ, g.alongY), g.alongX);
    return args[6] - field * args[5];
}

// f_flange_cover(spikiness, inverse size, flange, threshold): the sum of the three Gaussians.
double FlangeCover(const double* args, const Context&) {
    const AxisGaussians g(args, args[3], args[4]);
    return args[6] - (g.alongZ + g.alongY + g.alongX) * args[5];
}

// f_isect_ellipsoids(eccentricity, inverse size, diameter, threshold): the intersection of the
// three ellipsoids, through the smallest of their Gaussians.
double IsectEllipsoids(const double* args, const Context&) {
    const AxisGaussians g(args, args[3], args[4]);
    const double field = std::min(std::min(g.alongZ, g.alongY), g.alongX);
    return args[6] - field * args[5];
}

// f_spikes(spikiness, hollowness, size, roundness, fatness): a round Gaussian (roundness as
// inverse size, fatness as strength) less the three axis Gaussians, times -size.
double Spikes(const double* args, const Context&) {
    const double xx = args[0] * args[0], yy = args[1] * args[1], zz = args[2] * args[2];
    const AxisGaussians g(args, args[3], args[4]);
    const double field =
        std::exp(-(xx + yy + zz) * args[6]) * args[7] - g.alongZ - g.alongY - g.alongX;
    return -field * args[5];
}

// f_quantum(unused): a hydrogen-like d orbital about the y axis, with R = 2|p| and θ the angle
// from +y: 12 - (R² e^(-R/3) (3cos²θ - 1))², over 10. POV-Ray moves a point on the y axis to
// x = 1e-6 first, and writes 1/3 as 0.33333333; nsc does both.
double Quantum(const double* args, const Context&) {
    double x = args[0];
    const double y = args[1], z = args[2];
    if (x == 0 && z == 0) x = 1e-6;
    const double axial = std::sqrt(x * x + z * z);
    const double cosTheta = std::cos(std::atan2(axial, y));
    const double R = std::sqrt(axial * axial + y * y) * 2.;
    const double amplitude = R * R * std::exp(-R * 0.33333333) * (3. * cosTheta * cosTheta - 1);
    return (amplitude * amplitude - 12.0) * (-0.1);
}

}  // namespace nsc::function::internal
