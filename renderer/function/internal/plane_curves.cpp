// Curves of the (x, y) plane made into surfaces: extruded along z, or, with their SOR switch on,
// swept around the y axis (support.h's PlanePoint; the last three parameters are always the
// switch, the offset and the angle). Each is its polynomial times the field strength, clamped:
// to [-limit, limit] for the algebraic cylinders, whose second parameter is that limit, and to
// [-10, 10] for the others.
#include <cmath>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"

namespace nsc::function::internal {

namespace {

// The curve's point and its squares.
struct Plane {
    Plane(const double* args, int sorIndex) : p(PlanePoint(args, args + sorIndex)) {
        xx = p.x * p.x;
        yy = p.y * p.y;
    }
    CurvePoint p;
    double xx, yy;
};

}  // namespace

// f_algbr_cyl1(strength, limit, SOR): y² = x² - x²|x|. Unlike the other three, POV-Ray negates
// the clamped value.
double AlgebraicCylinder1(const double* args, const Context&) {
    const Plane c(args, 5);
    const double poly = -(c.xx * std::fabs(c.p.x) - c.xx + c.yy);
    return -Clamped(args[3], poly, args[4]);
}

// f_algbr_cyl2(strength, limit, SOR): 2x⁴ - 3x²y + y² - 2y³ + y⁴ = 0.
double AlgebraicCylinder2(const double* args, const Context&) {
    const Plane c(args, 5);
    const double y = c.p.y;
    const double poly = -(2 * c.xx * c.xx - 3 * c.xx * y + c.yy - 2 * c.yy * y + c.yy * c.yy);
    return Clamped(args[3], poly, args[4]);
}

// f_algbr_cyl3(strength, limit, SOR): x⁴ + x²y² - 2x²y - xy² + y² = 0.
double AlgebraicCylinder3(const double* args, const Context&) {
    const Plane c(args, 5);
    const double x = c.p.x, y = c.p.y;
    const double poly = -(c.xx * c.xx + c.xx * c.yy - 2 * c.xx * y - x * c.yy + c.yy);
    return Clamped(args[3], poly, args[4]);
}

// f_algbr_cyl4(strength, limit, SOR): x⁴ + y⁴ + 2x²y² + 3x²y - y³ = 0.
double AlgebraicCylinder4(const double* args, const Context&) {
    const Plane c(args, 5);
    const double y = c.p.y;
    const double poly = -(c.xx * c.xx + c.yy * c.yy + 2 * c.xx * c.yy + 3 * c.xx * y - c.yy * y);
    return Clamped(args[3], poly, args[4]);
}

// f_devils_curve_2d(strength, x factor a, y factor b, SOR): x²(x² - a²) = y²(y² - b²).
double DevilsCurve2d(const double* args, const Context&) {
    const Plane c(args, 6);
    const double a = args[4], b = args[5];
    return Clamped(args[3], -(c.xx * (c.xx - a * a) - c.yy * (c.yy - b * b)));
}

// f_folium_surface_2d(strength, neck n, divergence d, SOR): y²(1 + (d - 4n)x) + (1 + d)x² = 0.
double FoliumSurface2d(const double* args, const Context&) {
    const Plane c(args, 6);
    const double n = args[4], d = args[5];
    return Clamped(args[3], -(c.yy * (1 + (d - 4 * n) * c.p.x) + c.xx * (1 + d)));
}

// f_kampyle_of_eudoxus_2d(strength, dimple d, closeness c, SOR): y² = c²x⁴ - c³d x². (The 3d
// surface's last term is c²d²x²; POV-Ray's 2d form has c³d, and nsc keeps it.)
double KampyleOfEudoxus2d(const double* args, const Context&) {
    const Plane p(args, 6);
    const double d = args[4], c = args[5];
    return Clamped(args[3], -(p.yy - c * c * p.xx * p.xx + c * c * d * c * p.xx));
}

// f_lemniscate_of_gerono_2d(strength, size s, width w, SOR): y² = w²s²x² - w²x⁴.
double LemniscateOfGerono2d(const double* args, const Context&) {
    const Plane c(args, 6);
    const double s = args[4], w = args[5];
    return Clamped(args[3], -(c.yy - w * w * s * s * c.xx + w * w * c.xx * c.xx));
}

// f_piriform_2d(strength, size a, size b, fatness f, SOR): y² = f²(a x³ + b x⁴).
double Piriform2d(const double* args, const Context&) {
    const Plane c(args, 7);
    const double a = args[4], b = args[5], f = args[6];
    return Clamped(args[3], -(c.yy - a * f * f * c.xx * c.p.x - b * f * f * c.xx * c.xx));
}

// f_strophoid_2d(strength, bulb size b, sharpness s, fatness f, SOR): (s - x)y² = f²x²(b + x).
double Strophoid2d(const double* args, const Context&) {
    const Plane c(args, 7);
    const double b = args[4], s = args[5], f = args[6];
    const double ff = f * f;
    return Clamped(args[3], -((s - c.p.x) * c.yy - ff * b * c.xx - ff * c.xx * c.p.x));
}

// f_witch_of_agnesi_2d(strength, size a, height h, SOR): y(x² + a²) = h.
double WitchOfAgnesi2d(const double* args, const Context&) {
    const Plane c(args, 6);
    const double a = args[4], h = args[5];
    return Clamped(args[3], -(a * a * c.p.y + c.xx * c.p.y - h));
}

}  // namespace nsc::function::internal
