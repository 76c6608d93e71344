// julia: the Julia set of c = juliaC in the x-y plane, z -> z^n + c from z = x + yi, escaping
// beyond |z| = 2; exponents 2, 3 and 4 are written out as POV-Ray does, higher ones expanded.
#include "renderer/texture/patterns/fractal_colour.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double JuliaValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    const double cr = pattern.juliaC.x, ci = pattern.juliaC.y;
    double a = p.x, b = p.y;
    double a2 = a * a, b2 = b * b;
    double minDistance2 = a2 + b2;
    const int n = pattern.fractalExponent;
    for (int i = 0; i < pattern.maxIterations; ++i) {
        if (n == 2) {
            b = 2.0 * a * b + ci;
            a = a2 - b2 + cr;
        } else if (n == 3) {
            b = 3.0 * a2 * b - b2 * b + ci;
            a = a2 * a - 3.0 * a * b2 + cr;
        } else if (n == 4) {
            b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
            a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
        } else {
            double re, im;
            FractalPower(a, b, n, re, im);
            a = re + cr;
            b = im + ci;
        }
        a2 = a * a;
        b2 = b * b;
        const double distance2 = a2 + b2;
        if (distance2 < minDistance2) minDistance2 = distance2;
        if (distance2 > 4.0) return FractalExterior(pattern, i, a, b);
    }
    return FractalInterior(pattern, a, b, minDistance2);
}

}  // namespace nsc::texture::patterns
