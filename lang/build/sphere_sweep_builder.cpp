// sphere_sweep { linear_spline | b_spline | cubic_spline N, <C1>, R1, ... [tolerance T] }:
// POV-Ray's swept sphere. The spline's pieces are joined by the renderer
// (renderer/shapes/sphere_sweep.cpp); here the spheres are read and counted.
#include <cmath>
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

scene::Shape BuildSphereSweep(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    using Spline = scene::SphereSweep::Spline;
    scene::SphereSweep s;
    const SourceLoc kindAt = r.HereLoc();
    if (r.AcceptKeyword("linear_spline")) {
        s.spline = Spline::Linear;
    } else if (r.AcceptKeyword("b_spline")) {
        s.spline = Spline::BSpline;
    } else if (r.AcceptKeyword("cubic_spline")) {
        s.spline = Spline::Cubic;
    } else {
        ev.Fail(kindAt, "sphere_sweep: expected linear_spline, b_spline or cubic_spline");
    }
    SourceLoc at;
    const int n = ReadPointCount(ev, r, "sphere_sweep", at);
    // POV-Ray's least: two spheres for a linear sweep, four for the cubic splines.
    const int least = s.spline == Spline::Linear ? 2 : 4;
    if (n < least)
        ev.Fail(at, "sphere_sweep: " + std::string(s.spline == Spline::Linear ? "a linear" : "a ") +
                        (s.spline == Spline::Linear ? "" : "spline ") + "sweep needs at least " +
                        std::to_string(least) + " spheres, got " + std::to_string(n));
    for (int i = 0; i < n; ++i) {
        const SourceLoc here = r.HereLoc();
        if (r.AtEnd() || !r.PeekNumeric())
            ev.Fail(r.AtEnd() ? loc : here, "sphere_sweep: expected " + std::to_string(n) +
                                                " spheres, got " + std::to_string(i));
        const std::string which = "sphere " + std::to_string(i + 1);
        const glm::dvec3 c =
            ReadCheckedPoint(ev, r, "the centre of " + which, "sphere_sweep: ", "the centre");
        const double radius =
            ReadCheckedFloat(ev, r, "the radius of " + which, "sphere_sweep: the radius");
        s.spheres.emplace_back(c, radius);
    }
    if (r.AcceptKeyword("tolerance"))
        s.tolerance =
            ReadCheckedFloat(ev, r, "the sphere_sweep tolerance", "sphere_sweep: the tolerance");
    return s;
}

}  // namespace nsc::lang
