// sor { N, <R0, Y0>, ... [open] [sturm] }: POV-Ray's surface of revolution, with its checks
// on the points.
#include <cmath>
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

scene::Shape BuildSor(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Sor s;
    SourceLoc at;
    const int n = ReadPointCount(ev, r, "sor", at);
    if (n < 4) ev.Fail(at, "sor: needs at least four points, got " + std::to_string(n));
    double previous = 0;  // the height of the point before
    s.points = ReadPoints2(ev, r, loc, "sor", n, [&](int i, glm::dvec2 p, SourceLoc pointAt) {
        // POV-Ray's rules: no negative radius; the heights rise from the second point to the
        // one before the last (the first and last only set slopes).
        if (p.x < 0)
            ev.Fail(pointAt,
                    "sor: point " + std::to_string(i + 1) + " has a negative radius " + Num(p.x));
        if (i > 1 && i < n - 1 && p.y <= previous)
            ev.Fail(pointAt, "sor: point " + std::to_string(i + 1) + " is not higher than point " +
                                 std::to_string(i) + " (the heights must rise)");
        previous = p.y;
    });
    // POV-Ray's check when it builds the pieces: each slope needs two different heights.
    for (int i = 0; i + 3 < n; ++i)
        if (std::fabs(s.points[i + 2].y - s.points[i].y) < 1e-10 ||
            std::fabs(s.points[i + 3].y - s.points[i + 1].y) < 1e-10)
            ev.Fail(loc, "sor: points " + std::to_string(i + 1) + " and " + std::to_string(i + 3) +
                             " (or " + std::to_string(i + 2) + " and " + std::to_string(i + 4) +
                             ") are at the same height");
    ReadOpenSturm(r, &s.open, &s.sturm);
    return s;
}

}  // namespace nsc::lang
