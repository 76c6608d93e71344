// The algebraic surfaces: each is the zero set of a polynomial p(x, y, z). The function is
// -p (or p: the sign is POV-Ray's, chosen so the solid is where it is negative) times the
// first extra parameter, the field strength, clamped to [-10, 10] (support.h's Clamped).
// Where a surface has more parameters, its comment says what they are.
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

namespace {

// The coordinates of a point and their squares.
struct Point {
    explicit Point(const double* args)
        : x(args[0]), y(args[1]), z(args[2]), xx(x * x), yy(y * y), zz(z * z) {}
    double x, y, z;
    double xx, yy, zz;
};

// The quartic f_cushion and f_odd share.
double CushionPolynomial(const Point& p) {
    const double xx = p.xx, yy = p.yy, zz = p.zz, z = p.z;
    return zz * xx - zz * zz - 2 * z * xx + 2 * zz * z + xx - zz - (xx - z) * (xx - z) - yy * yy -
           2 * xx * yy - yy * zz + 2 * yy * z + yy;
}

}  // namespace

// f_bicorn(strength, scale a): y²(a² - x² - z²) = (x² + z² + 2ay - a²)².
double Bicorn(const double* args, const Context&) {
    const Point p(args);
    const double a = args[4];
    const double aa = a * a;
    const double q = p.xx + p.zz + 2 * a * p.y - aa;
    return Clamped(args[3], p.yy * (aa - (p.xx + p.zz)) - q * q);
}

// f_bifolia(strength, scale a): (x² + y² + z²)² = a (x² + z²) y.
double Bifolia(const double* args, const Context&) {
    const Point p(args);
    const double rr = p.xx + p.yy + p.zz;
    return Clamped(args[3], -(rr * rr - args[4] * (p.xx + p.zz) * p.y));
}

// f_boy_surface(strength, scale k): a sextic model of Boy's surface, the polynomial times k.
double BoySurface(const double* args, const Context&) {
    const Point p(args);
    const double w = 1 - p.z;  // the distance below the plane z = 1
    const double rho = p.xx + p.yy;
    const double root2 = std::sqrt(2.0);
    const double poly = 64 * w * w * w * p.zz * p.z -
                        48 * w * w * p.zz * (3 * p.xx + 3 * p.yy + 2 * p.zz) +
                        12 * w * p.z *
                            (27 * rho * rho - 24 * p.zz * rho +
                             36 * root2 * p.y * p.z * (p.yy - 3 * p.xx) + 4 * p.zz * p.zz) +
                        (9 * p.xx + 9 * p.yy - 2 * p.zz) *
                            (-81 * rho * rho - 72 * p.zz * rho +
                             108 * root2 * p.x * p.z * (p.xx - 3 * p.yy) + 4 * p.zz * p.zz);
    return Clamped(args[3], args[4] * poly);
}

// f_crossed_trough(strength): y = x² z².
double CrossedTrough(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], p.xx * p.zz - p.y);
}

// f_cubic_saddle(strength): z = x³ - y³.
double CubicSaddle(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.x - p.yy * p.y - p.z));
}

// f_cushion(strength).
double Cushion(const double* args, const Context&) {
    return Clamped(args[3], CushionPolynomial(Point(args)));
}

// f_devils_curve(strength): x⁴ + 2x²z² - 0.36x² - y⁴ + 0.25y² + z⁴ = 0.
double DevilsCurve(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.xx + 2 * p.xx * p.zz - 0.36 * p.xx - p.yy * p.yy +
                              0.25 * p.yy + p.zz * p.zz));
}

// f_enneper(strength): Enneper's minimal surface as POV-Ray 3.7 evaluates it, a³ = 6b² with
// a = (y² - x²)/(2z) + 2z²/9 and b = (y² - x²)/(4z), where z, in the denominators only, is
// raised to 0.2 when |z| < 0.2. The textbook form has the further terms 2/3 in a and
// -(x² + y² + 8z²/9)/4 + 2/9 in b; POV-Ray writes their constants as integer quotients, which
// are 0, so they vanish. nsc keeps POV-Ray's surface.
double Enneper(const double* args, const Context&) {
    const Point p(args);
    const double zd = std::fabs(p.z) < 0.2 ? 0.2 : p.z;
    const double a = (p.yy - p.xx) / (2 * zd) + 2 * p.zz / 9;
    const double b = (p.yy - p.xx) / (4 * zd);
    return Clamped(args[3], -(a * a * a - 6 * b * b));
}

// f_folium_surface(strength, neck n, divergence d): (y² + z²)(1 + (d - 4n)x) + (1 + d)x² = 0.
// (The polynomial is not negated, unlike its 2d form.)
double FoliumSurface(const double* args, const Context&) {
    const Point p(args);
    const double n = args[4], d = args[5];
    return Clamped(args[3], (p.yy + p.zz) * (1 + (d - 4 * n) * p.x) + p.xx * (1 + d));
}

// f_glob(strength): y² + z² = x⁴(x + 1)/2.
double Glob(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], 0.5 * p.xx * p.xx * p.x + 0.5 * p.xx * p.xx - (p.yy + p.zz));
}

// f_heart(strength): (2x² + y² + z² - 1)³ = (0.1x² + y²)z³.
double Heart(const double* args, const Context&) {
    const Point p(args);
    const double q = 2 * p.xx + p.yy + p.zz - 1;
    return Clamped(args[3], -(q * q * q - 0.1 * p.xx * p.zz * p.z - p.yy * p.zz * p.z));
}

// f_hunt_surface(strength): 4(x² + y² + z² - 13)³ + 27(3x² + y² - 4z² - 12)² = 0.
double HuntSurface(const double* args, const Context&) {
    const Point p(args);
    const double q = p.xx + p.yy + p.zz - 13;
    const double w = 3 * p.xx + p.yy - 4 * p.zz - 12;
    return Clamped(args[3], -(4 * q * q * q + 27 * w * w));
}

// f_kampyle_of_eudoxus(strength, dimple d, closeness c): y² + z² = c²x⁴ - c²d²x².
double KampyleOfEudoxus(const double* args, const Context&) {
    const Point p(args);
    const double d = args[4], c = args[5];
    return Clamped(args[3], -((p.yy + p.zz) - c * c * p.xx * p.xx + c * c * d * d * p.xx));
}

// f_klein_bottle(strength): an immersion of the Klein bottle; with s = x² + y² + z²,
// (s + 2y - 1)((s - 2y - 1)² - 8z²) + 16xz(s - 2y - 1) = 0.
double KleinBottle(const double* args, const Context&) {
    const Point p(args);
    const double s = p.xx + p.yy + p.zz;
    const double plus = s + 2 * p.y - 1, minus = s - 2 * p.y - 1;
    return Clamped(args[3], -(plus * (minus * minus - 8 * p.zz) + 16 * p.x * p.z * minus));
}

// f_kummer_surface_v1(strength): x⁴ + y⁴ + z⁴ - x² - y² - z² - x²y² - x²z² - y²z² + 1 = 0.
double KummerSurfaceV1(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.xx + p.yy * p.yy + p.zz * p.zz - p.xx - p.yy - p.zz -
                              p.xx * p.yy - p.xx * p.zz - p.yy * p.zz + 1));
}

// f_kummer_surface_v2(strength, rod width a, divergence b, rod length c):
// x⁴ + y⁴ + z⁴ + a(x² + y² + z²) + b(x²y² + x²z² + y²z²) + cxyz = 1.
double KummerSurfaceV2(const double* args, const Context&) {
    const Point p(args);
    const double a = args[4], b = args[5], c = args[6];
    return Clamped(args[3],
                   -(p.xx * p.xx + p.yy * p.yy + p.zz * p.zz + a * (p.xx + p.yy + p.zz) +
                     b * (p.xx * p.yy + p.xx * p.zz + p.yy * p.zz) + c * p.x * p.y * p.z - 1));
}

// f_lemniscate_of_gerono(strength): y² + z² = x² - x⁴, the figure eight turned about x.
double LemniscateOfGerono(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.xx - p.xx + p.yy + p.zz));
}

// f_mitre(strength): 4x²(x² + y² + z²) = y²(1 - y² - z²).
double Mitre(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(4 * p.xx * (p.xx + p.yy + p.zz) - p.yy * (1 - p.yy - p.zz)));
}

// f_nodal_cubic(strength): y³ + z³ = 6yz, the folium of Descartes extruded along x.
double NodalCubic(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.yy * p.y + p.zz * p.z - 6 * p.y * p.z));
}

// f_odd(strength): POV-Ray gives it the same polynomial as f_cushion.
double Odd(const double* args, const Context&) {
    return Clamped(args[3], CushionPolynomial(Point(args)));
}

// f_paraboloid(strength): y = x² + z².
double Paraboloid(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx - p.y + p.zz));
}

// f_pillow(strength): x⁴ + y⁴ + z⁴ = x² + y² + z².
double Pillow(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], p.xx * p.xx + p.yy * p.yy + p.zz * p.zz - (p.xx + p.yy + p.zz));
}

// f_piriform(strength): y² + z² = x³ - x⁴, the pear; its clamped value is negated afterwards.
double Piriform(const double* args, const Context&) {
    const Point p(args);
    return -Clamped(args[3], -((p.xx * p.xx - p.xx * p.x) + p.yy + p.zz));
}

// f_quartic_paraboloid(strength): y = x⁴ + z⁴.
double QuarticParaboloid(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.xx + p.zz * p.zz - p.y));
}

// f_quartic_saddle(strength): y = x⁴ - z⁴.
double QuarticSaddle(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.xx - p.zz * p.zz - p.y));
}

// f_quartic_cylinder(strength, diameter d, width w): (x² + z²)(y² + w²) = w²d².
double QuarticCylinder(const double* args, const Context&) {
    const Point p(args);
    const double d = args[4], w = args[5];
    const double ww = w * w;
    return Clamped(args[3], -((p.xx + p.zz) * p.yy + ww * (p.xx + p.zz) - ww * d * d));
}

// f_steiners_roman(strength): x²y² + x²z² + y²z² + xyz = 0.
double SteinersRoman(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx * p.yy + p.xx * p.zz + p.yy * p.zz + p.x * p.y * p.z));
}

// f_strophoid(strength, bulb size b, sharpness s, fatness f): (s - x)(y² + z²) = f²x²(b + x).
double Strophoid(const double* args, const Context&) {
    const Point p(args);
    const double b = args[4], s = args[5], f = args[6];
    const double ff = f * f;
    return Clamped(args[3], -((s - p.x) * (p.yy + p.zz) - ff * b * p.xx - ff * p.xx * p.x));
}

// f_umbrella(strength): x² = yz², Whitney's umbrella.
double Umbrella(const double* args, const Context&) {
    const Point p(args);
    return Clamped(args[3], -(p.xx - p.y * p.zz));
}

// f_witch_of_agnesi(strength, width a): y(x² + z² + a) = a, a spike about 1 high.
double WitchOfAgnesi(const double* args, const Context&) {
    const Point p(args);
    const double a = args[4];
    return Clamped(args[3], -(a * (p.y - 1) + (p.xx + p.zz) * p.y));
}

}  // namespace nsc::function::internal
