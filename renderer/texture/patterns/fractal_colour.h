// How POV-Ray's fractal patterns (mandel, julia, magnet) turn an orbit into a value: the
// exterior types for a point that escapes, the interior types for one that does not within
// max_iteration steps.
#pragma once

#include <cmath>

#include "renderer/scene/pattern.h"

namespace nsc::texture::patterns {

/// The value of a point whose orbit escaped at iteration `iterations` (from 0) at a + bi.
inline double FractalExterior(const scene::Pattern& pattern, int iterations, double a, double b) {
    const double f = pattern.exteriorFactor;
    switch (pattern.exteriorType) {
        case 0:
            return f;
        case 1:
            return static_cast<double>(iterations) / static_cast<double>(pattern.maxIterations);
        case 2:
            return a * f;
        case 3:
            return b * f;
        case 4:
            return a * a * f;
        case 5:
            return b * b * f;
        case 6:
            return std::sqrt(a * a + b * b) * f;
        default:
            return 0.0;
    }
}

/// The value of a point whose orbit stayed bounded, ending at a + bi, its least squared
/// distance from the origin `minDistance2`.
inline double FractalInterior(const scene::Pattern& pattern, double a, double b,
                              double minDistance2) {
    const double f = pattern.interiorFactor;
    switch (pattern.interiorType) {
        case 0:
            return f;
        case 1:
            return std::sqrt(minDistance2) * f;
        case 2:
            return a * f;
        case 3:
            return b * f;
        case 4:
            return a * a * f;
        case 5:
            return b * b * f;
        case 6:
            return a * a + b * b * f;  // sic: POV-Ray scales b² only
        default:
            return 0.0;
    }
}

/// z^n of z = a + bi for an integer n >= 2, as POV-Ray's mandelx/juliax expand it: the real
/// part the even binomial terms, the imaginary part the odd ones, with the signs of i^k.
inline void FractalPower(double a, double b, int n, double& real, double& imaginary) {
    auto binomial = [n](int k) {
        double c = 1;
        for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
        const int whole = static_cast<int>(std::lround(c));
        return (k & 2) != 0 ? -whole : whole;
    };
    real = std::pow(a, n);
    for (int k = 2; k <= n; k += 2) real += binomial(k) * std::pow(a, n - k) * std::pow(b, k);
    imaginary = 0;
    for (int k = 1; k <= n; k += 2) imaginary += binomial(k) * std::pow(a, n - k) * std::pow(b, k);
}

}  // namespace nsc::texture::patterns
