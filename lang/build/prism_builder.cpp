// prism { [linear_sweep | conic_sweep] [linear_spline | quadratic_spline | cubic_spline |
// bezier_spline] H1, H2, N, <P0>, ... [open] [sturm] }: POV-Ray's prism, with its point counts,
// its closing rules (several sub-polygons in one prism) and its warnings.
#include <cmath>
#include <string>
#include <utility>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

using scene::SplineKind;
using Sweep = scene::Prism::Sweep;

// POV-Ray's EPSILON: points this close in both coordinates are the same point.
constexpr double kSame = 1e-10;

bool Same(glm::dvec2 a, glm::dvec2 b) {
    return std::fabs(a.x - b.x) < kSame && std::fabs(a.y - b.y) < kSame;
}

// POV-Ray's closing check. A linear sub-polygon ends where its first point comes back; a
// quadratic one starts with a control point, then its first point, and ends at that point
// again; a cubic one has one more control point after that. Bezier pieces must each start
// where the one before ends (the last before the first). True when the last sub-polygon is
// closed; `first` is then what closes an open linear one.
bool Closed(SplineKind kind, const std::vector<glm::dvec2>& p, glm::dvec2& first) {
    const int n = static_cast<int>(p.size());
    if (kind == SplineKind::Bezier) {
        for (int i = 0; i < n; i += 4)
            if (!Same(p[i], p[(i - 1 + n) % n])) return false;
        return true;
    }
    const int skip = kind == SplineKind::Linear ? 1 : kind == SplineKind::Quadratic ? 2 : 3;
    int i = kind == SplineKind::Linear ? 1 : 2;
    first = p[i - 1];
    bool closed = false;
    for (; i < n; ++i) {
        closed = false;
        if (Same(first, p[i])) {
            i += skip;
            if (i < n) first = p[i];
            closed = true;
        }
    }
    return closed;
}

// The first point of each spline piece, as POV-Ray walks the points (a closed sub-polygon is
// followed by the next one's first piece); false when a piece would need points beyond the
// last (POV-Ray's "Too few points in prism").
bool Segments(SplineKind kind, const std::vector<glm::dvec2>& p, std::vector<std::uint32_t>& out) {
    const int n = static_cast<int>(p.size());
    const int reach = kind == SplineKind::Linear ? 1 : kind == SplineKind::Quadratic ? 2 : 3;
    // Where a piece ends, the point compared with the sub-polygon's first.
    const int end = kind == SplineKind::Linear ? 1 : 2;
    glm::dvec2 first = kind == SplineKind::Linear ? p[0] : p[1];
    for (int i = 0; i < n - 1; ++i) {
        if (i + reach >= n) return false;
        out.push_back(static_cast<std::uint32_t>(i));
        if (kind == SplineKind::Bezier) {
            i += 3;
        } else if (Same(p[i + end], first)) {
            i += reach;
            if (i + end < n) first = p[i + end];
        }
    }
    return true;
}

}  // namespace

scene::Shape BuildPrism(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    static constexpr struct {
        const char* keyword;
        SplineKind spline;
    } kSplines[] = {{"linear_spline", SplineKind::Linear},
                    {"quadratic_spline", SplineKind::Quadratic},
                    {"cubic_spline", SplineKind::Cubic},
                    {"bezier_spline", SplineKind::Bezier}};
    scene::Prism p;
    for (bool more = true; more;) {  // in any order; the last of each kind counts, as in POV-Ray
        more = false;
        for (const auto& s : kSplines)
            if (r.AcceptKeyword(s.keyword)) {
                p.spline = s.spline;
                more = true;
            }
        for (const auto& [keyword, sweep] :
             {std::pair{"linear_sweep", Sweep::Linear}, std::pair{"conic_sweep", Sweep::Conic}})
            if (r.AcceptKeyword(keyword)) {
                p.sweep = sweep;
                more = true;
            }
    }
    p.height1 = ReadCheckedFloat(ev, r, "the first prism height", "prism: the first height");
    p.height2 = ReadCheckedFloat(ev, r, "the second prism height", "prism: the second height");
    if (p.height1 > p.height2) std::swap(p.height1, p.height2);
    SourceLoc at;
    const int n = ReadPointCount(ev, r, "prism", at);
    static constexpr struct {
        int fewest;
        const char* text;
    } kFewest[] = {{3, "a linear_spline needs at least three points"},
                   {5, "a quadratic_spline needs at least five points"},
                   {6, "a cubic_spline needs at least six points"},
                   {4, "a bezier_spline needs four points per segment"}};
    const auto& fewest = kFewest[static_cast<int>(p.spline)];
    if (n < fewest.fewest || (p.spline == SplineKind::Bezier && n % 4 != 0))
        ev.Fail(at, std::string("prism: ") + fewest.text + ", got " + std::to_string(n));
    p.points = ReadPoints2(ev, r, loc, "prism", n);
    ReadOpenSturm(r, &p.open, &p.sturm);
    glm::dvec2 first{0};
    bool drawn = true;
    if (!Closed(p.spline, p.points, first)) {
        if (p.spline == SplineKind::Linear) {
            p.points.push_back(first);
            ev.Warn(loc, "prism: the linear spline is not closed; closing it (as POV-Ray does)");
        } else {
            drawn = false;
            ev.Warn(loc, "prism: the spline is not closed; the prism is ignored (as POV-Ray does)");
        }
    }
    if (!Segments(p.spline, p.points, p.segments))
        ev.Fail(loc,
                "prism: too few points: a sub-polygon is not closed or its control points are "
                "missing");
    if (!drawn) p.segments.clear();
    return p;
}

}  // namespace nsc::lang
