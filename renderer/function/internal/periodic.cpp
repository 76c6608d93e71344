// Patterns that repeat across a plane: hexagonal cells, a woven mesh, and a field of spikes.
#include <algorithm>
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

namespace {

// The point (x, y) in the hexagonal lattice f_hex_x and f_hex_y share (cells √3 wide in x and
// 3 tall in y), folded into one cell: (u, v) from the nearer of the cell's two lattice points,
// both non-negative; `farSide` tells whether v/u is past the 30° line, where the answer is
// measured across the neighbouring edge.
struct HexCell {
    explicit HexCell(const double* args) {
        const double root3 = std::sqrt(3.0);
        u = std::fabs(std::fmod(std::fabs(args[0]), root3) - root3 / 2);
        v = std::fabs(std::fmod(std::fabs(args[1]), 3) - 1.5);
        const double otherU = root3 / 2 - u, otherV = 1.5 - v;
        if (u * u + v * v > otherU * otherU + otherV * otherV) {
            u = otherU;
            v = otherV;
        }
        farSide = !(std::atan2(v, u) < kPi / 6);
    }
    double u, v;
    bool farSide;
};

// fmod(u, 2 period) moved into [0, 2 period), less period, made non-negative: the distance,
// across the thread direction, from the nearest thread of a family spaced 2 period apart.
double FromThread(double u, double period) {
    double r = std::fmod(u, period * 2);
    if (r < 0) r += period * 2;
    return std::fabs(r - period);
}

}  // namespace

// f_hex_x(unused): a distance within the hexagonal cell, a pattern of honeycomb lines in the
// (x, y) plane.
double HexX(const double* args, const Context&) {
    const HexCell cell(args);
    if (!cell.farSide) return cell.u;
    return std::cos(kPi / 3) * cell.u + std::sin(kPi / 3) * cell.v;
}

// f_hex_y(unused): f_hex_x's companion, the distance across the cell the other way.
double HexY(const double* args, const Context&) {
    const HexCell cell(args);
    if (!cell.farSide) return cell.v;
    return std::fabs(-std::sin(kPi / 3) * cell.u + std::cos(kPi / 3) * cell.v);
}

// f_mesh1(spacing x, spacing z, thickness, weave amplitude, y thickness): two families of
// threads, along z spaced `spacing x` apart and along x spaced `spacing z` apart, each
// weaving over and under the other with the given amplitude. The thickness divides the
// horizontal distances, the y thickness the vertical ones: the distance to the nearest thread.
double Mesh1(const double* args, const Context&) {
    const double x = args[0], y = args[1], z = args[2];
    const double px = args[3], pz = args[4], thick = args[5], amplitude = args[6];
    const double yThick = args[7];
    const double waveX = kPi / px, waveZ = kPi / pz;

    // Each thread's negated distance; the nearest is the largest.
    const auto thread = [&](double across, double height) {
        return -std::sqrt(height * height + across * across);
    };
    double nearest =
        thread(FromThread(x, px) * thick, (y - std::cos(z * waveZ) * amplitude) * yThick);
    nearest = std::max(
        thread(FromThread(x - px, px) * thick, (y + std::cos(z * waveZ) * amplitude) * yThick),
        nearest);
    nearest = std::max(
        thread(FromThread(z, pz) * thick, (y + std::cos(x * waveX) * amplitude) * yThick), nearest);
    return -std::max(
        thread(FromThread(z - pz, pz) * thick, (y - std::cos(x * waveX) * amplitude) * yThick),
        nearest);
}

// f_spikes_2d(height h, frequency x a, frequency z b, decay d): the height field
// y = h cos(ax) cos(bz) e^(-d(x² + z²)), negative below it.
double Spikes2d(const double* args, const Context&) {
    const double x = args[0], y = args[1], z = args[2];
    return -(args[3] * std::cos(args[4] * x) * std::cos(args[5] * z) *
                 std::exp(-args[6] * (x * x + z * z)) -
             y);
}

}  // namespace nsc::function::internal
