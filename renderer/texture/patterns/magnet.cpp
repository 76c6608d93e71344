// magnet: POV-Ray's two magnetic fractals in the x-y plane, each as a Mandelbrot form (the
// parameter is the point, z starts at 0) or a Julia form (the parameter is juliaC, z starts at
// the point). Type 1 iterates z -> ((z² + c - 1) / (2z + c - 2))², type 2 its cubic
// relative. An orbit escapes beyond |z|² = 10000 or when it comes within 0.01 of 1.
#include "renderer/texture/patterns/fractal_colour.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double MagnetValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    double cr, ci, a, b, a2, b2, minDistance2;
    if (pattern.magnetJulia) {
        cr = pattern.juliaC.x;
        ci = pattern.juliaC.y;
        a = p.x;
        b = p.y;
        a2 = a * a;
        b2 = b * b;
        minDistance2 = a2 + b2;
    } else {
        cr = p.x;
        ci = p.y;
        a = a2 = 0;
        b = b2 = 0;
        minDistance2 = 10000;
    }
    // Type 2's constants: (c - 1), (c - 2) and their product.
    const double c1r = cr - 1, c2r = cr - 2;
    const double c1c2r = c1r * c2r - ci * ci;
    const double c1c2i = (c1r + c2r) * ci;
    for (int i = 0; i < pattern.maxIterations; ++i) {
        double t1r, t1i, t2r, t2i;
        if (pattern.magnetType == 2) {
            t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
            t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
            t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
            t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
        } else {
            t1r = a2 - b2 + cr - 1;
            t1i = 2 * a * b + ci;
            t2r = 2 * a + cr - 2;
            t2i = 2 * b + ci;
        }
        const double t = t2r * t2r + t2i * t2i;
        a = (t1r * t2r + t1i * t2i) / t;
        b = (t1i * t2r - t1r * t2i) / t;
        b2 = b * b;
        b = 2 * a * b;
        a = a * a - b2;
        a2 = a * a;
        b2 = b * b;
        const double distance2 = a2 + b2;
        if (distance2 < minDistance2) minDistance2 = distance2;
        const double nearOne = a - 1;
        if (distance2 > 10000.0 || nearOne * nearOne + b2 < 1 / 10000.0)
            return FractalExterior(pattern, i, a, b);
    }
    return FractalInterior(pattern, a, b, minDistance2);
}

}  // namespace nsc::texture::patterns
