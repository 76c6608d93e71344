#include "lang/build/geometry_limits.h"

#include <algorithm>
#include <cmath>

#include "lang/build/shape_table.h"

namespace nsc::lang {

// ---- limits on the numbers that become geometry ----
//
// kMaxMagnitude bounds every coordinate, radius, plane distance and knot, each NURBS weight
// (from 1 / kMaxMagnitude to kMaxMagnitude), every transform's scale factors (the same range:
// its 3x3 part and that part's inverse have no entry beyond it) and, after each transform, where
// the object reaches in the world. It comes from the narrowest arithmetic geometry meets:
//  - the seed map hands camera-space coordinates and depths to OpenGL as 32-bit floats
//    (largest 3.4e38): measured, seedmap found a patch 1e35 across seen from 5e35 and lost one
//    seen from 5e38 that clip still hit;
//  - doubles (largest 1.8e308) hold the products the renderer forms: squared distances and box
//    diagonals (12 M^2 for coordinates of magnitude M), Cramer determinants of two derivatives
//    (each up to the degree, 15, times a difference of two weighted coordinates), a triangle's
//    triple products (cubes: triangles and the mesh method lost a triangle 1e103 across), the
//    sphere's a * discriminant and the torus's quartic (fourth powers: a sphere of radius 1e78
//    scaled by 1e-78 vanished), and knot spans (differences of two knots; +-1e308 made a span
//    infinite and the patch vanished in all four methods).
// With M = 1e30 the seed map's coordinates stay eight orders of magnitude inside floats, a
// weighted coordinate is at most M^2 = 1e60, and the highest products above (fourth powers of
// weighted values, 1e240) stay far from overflow; a transform's determinant (a product of
// three scale factors, which the renderer tests to decide whether an object can be rendered)
// is between 1e-90 and 1e90; a ray's direction brought into object space through the inverse
// is at most M times longer or shorter, so its square neither overflows nor underflows.
// 1e30 m is a thousand times the observable universe, so no real scene meets the limit.
// (kMaxMagnitude is in builders.h: the camera is held to it too.)

[[noreturn]] void FailTooLarge(Evaluator& ev, SourceLoc at, const std::string& subject, double v) {
    ev.Fail(at, subject + " is " + Num(v) + ", too large: nsc limits geometry to magnitudes of " +
                    Num(kMaxMagnitude) + " (larger values overflow the renderer's arithmetic)");
}

void CheckMagnitude(Evaluator& ev, SourceLoc at, std::string_view subject, double v) {
    if (!(std::fabs(v) <= kMaxMagnitude)) FailTooLarge(ev, at, std::string(subject), v);
}

void CheckPoint(Evaluator& ev, SourceLoc at, std::string_view prefix, std::string_view noun,
                glm::dvec3 v, std::size_t index) {
    for (int i = 0; i < 3; ++i) {
        if (!(std::fabs(v[i]) <= kMaxMagnitude)) {
            // Appended, not `+`: GCC 12's -Wrestrict misreads the sum (GCC bug 105329).
            std::string subject(prefix);
            subject += "a coordinate of ";
            subject += noun;
            if (index > 0) {
                subject += ' ';
                subject += std::to_string(index);
            }
            FailTooLarge(ev, at, subject, v[i]);
        }
    }
}

glm::dvec3 ReadCheckedPoint(Evaluator& ev, BlockReader& r, std::string_view field,
                            std::string_view prefix, std::string_view noun) {
    const SourceLoc at = r.HereLoc();
    const glm::dvec3 v = r.NextVec3(field);
    CheckPoint(ev, at, prefix, noun, v);
    return v;
}

double ReadCheckedFloat(Evaluator& ev, BlockReader& r, std::string_view field,
                        std::string_view subject) {
    const SourceLoc at = r.HereLoc();
    const double v = r.NextFloat(field);
    CheckMagnitude(ev, at, subject, v);
    return v;
}

void CheckPlaced(Evaluator& ev, const ObjNode& node, SourceLoc at, const std::string& what,
                 const std::string& how) {
    auto after = [&] { return what + ": after this " + how + ", "; };  // built only to fail
    if (node.isLight) {
        const glm::dvec3* points[2] = {&node.light.position, &node.light.pointAt};
        for (const glm::dvec3* p : points)
            for (int i = 0; i < 3; ++i)
                if (!(std::fabs((*p)[i]) <= kMaxMagnitude))
                    FailTooLarge(ev, at,
                                 after() + "a coordinate of the light's " +
                                     (p == points[0] ? "position" : "point_at"),
                                 (*p)[i]);
        return;
    }
    if (std::holds_alternative<scene::Csg>(node.obj.shape)) {
        for (const ObjNode& c : node.children) CheckPlaced(ev, c, at, what, how);
        return;
    }
    const glm::dmat4& m = node.obj.worldFromObject;
    glm::dmat3 linear(m);
    double largest = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) largest = std::max(largest, std::fabs(linear[c][r]));
    if (!(largest <= kMaxMagnitude))
        FailTooLarge(ev, at, after() + "the object's largest scale factor", largest);
    const double det = glm::determinant(linear);
    const glm::dmat3 inv = glm::inverse(linear);
    double inverseLargest = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) inverseLargest = std::max(inverseLargest, std::fabs(inv[c][r]));
    if (det == 0 || !(inverseLargest <= kMaxMagnitude)) {
        // For the message: 1 / the inverse's largest entry, or where the determinant underflowed
        // (scale 1e-300 on all three axes) the smallest column, both exact for a pure scale.
        auto size = [](glm::dvec3 c) {
            return std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z)});
        };
        double smallest = std::min({size(linear[0]), size(linear[1]), size(linear[2])});
        if (det != 0 && std::isfinite(inverseLargest) && inverseLargest > 0)
            smallest = 1 / inverseLargest;
        ev.Fail(at, after() + "the object's smallest scale factor is " + Num(smallest) +
                        ", too small: a transform may scale by " + Num(1 / kMaxMagnitude) + " to " +
                        Num(kMaxMagnitude) +
                        " (rays reach the object through its "
                        "inverse, which would overflow the renderer's arithmetic)");
    }
    glm::dvec3 lo, hi;
    if (!ObjectBoxOf(node.obj.shape, lo, hi)) return;
    // The world box of the object box: centre moved by m, half-size by |linear|.
    glm::dvec3 centre = 0.5 * lo + 0.5 * hi, half = 0.5 * hi - 0.5 * lo;
    glm::dvec3 wc = glm::dvec3(m * glm::dvec4(centre, 1.0));
    for (int r = 0; r < 3; ++r) {
        double extent = std::fabs(linear[0][r]) * half.x + std::fabs(linear[1][r]) * half.y +
                        std::fabs(linear[2][r]) * half.z;
        double reach = std::fabs(wc[r]) + extent;
        if (!(reach <= kMaxMagnitude))
            FailTooLarge(ev, at, after() + "the farthest world coordinate the object reaches",
                         reach);
    }
}

}  // namespace nsc::lang
