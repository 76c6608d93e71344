// disc { CENTER, NORMAL, RADIUS [, HOLE_RADIUS] } and polygon { N, <P0>, ... }: POV-Ray's flat
// shapes. The polygon's plane and its points in the plane's axes are found here, with
// POV-Ray's closing rule (several sub-polygons in one polygon).
#include <cmath>
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

constexpr double kEpsilon = 1e-10;   // POV-Ray's EPSILON: points this close are one point
constexpr double kOffPlane = 1e-10;  // POV-Ray's ZERO_TOLERANCE: farther is not in the plane

bool Same(const glm::dvec3& a, const glm::dvec3& b) {
    return std::fabs(a.x - b.x) < kEpsilon && std::fabs(a.y - b.y) < kEpsilon &&
           std::fabs(a.z - b.z) < kEpsilon;
}

double LengthSquared(const glm::dvec3& v) {
    return glm::dot(v, v);
}

}  // namespace

scene::Shape BuildDisc(Evaluator& ev, BlockReader& r, SourceLoc) {
    scene::Disc d;
    d.center = ReadCheckedPoint(ev, r, "the disc centre", "disc: ", "the centre");
    const SourceLoc at = r.HereLoc();
    const glm::dvec3 n = ReadCheckedPoint(ev, r, "the disc normal", "disc: ", "the normal");
    const double len = glm::length(n);
    if (!(len > 1e-10)) ev.Fail(at, "disc: degenerate (zero-length) normal");
    d.normal = n / len;
    d.radius = ReadCheckedFloat(ev, r, "the disc radius", "disc: the radius");
    if (r.PeekNumeric())
        d.holeRadius = ReadCheckedFloat(ev, r, "the disc hole radius", "disc: the hole radius");
    return d;
}

scene::Shape BuildPolygon(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    SourceLoc at = r.HereLoc();
    const double count = r.NextFloat("the number of polygon points");
    if (!(std::fabs(count) <= 1e6)) ev.Fail(at, "polygon: the number of points is too large");
    const int n = static_cast<int>(count);  // POV-Ray truncates it
    if (n < 3) ev.Fail(at, "polygon: needs at least three points, got " + std::to_string(n));
    std::vector<glm::dvec3> p;
    for (int i = 0; i < n; ++i) {
        at = r.HereLoc();
        if (r.AtEnd() || !r.PeekNumeric())
            ev.Fail(r.AtEnd() ? loc : at,
                    "polygon: expected " + std::to_string(n) + " points, got " + std::to_string(i));
        p.push_back(ReadCheckedPoint(ev, r, "polygon point " + std::to_string(i + 1),
                                     "polygon: ", "point"));
    }
    // POV-Ray's closing rule: a sub-polygon ends where its first point comes back, and the
    // next point starts another; an open last one is closed with its first point.
    glm::dvec3 first = p[0];
    bool closed = false;
    for (int i = 1; i < n; ++i) {
        closed = false;
        if (Same(first, p[i])) {
            ++i;
            if (i < n) first = p[i];
            closed = true;
        }
    }
    if (!closed) {
        p.push_back(first);
        ev.Warn(loc, "polygon: not closed; closing it (as POV-Ray does)");
    }
    // POV-Ray's frame: u towards the first point apart from the first, w normal to the first
    // point after that off their line.
    scene::Polygon out;
    const glm::dvec3 o = p[0];
    std::size_t i = 1;
    glm::dvec3 u(0), v(0), w(0);
    while (i < p.size() && !(LengthSquared(u = p[i] - o) > kEpsilon)) ++i;
    bool flat = i < p.size();
    for (++i; flat && i < p.size(); ++i) {
        v = p[i] - o;
        w = glm::cross(u, v);
        if (LengthSquared(v) > kEpsilon && LengthSquared(w) > kEpsilon) break;
    }
    if (!flat || i >= p.size()) {
        ev.Warn(loc, "polygon: its points are on one line; it is ignored (as POV-Ray does)");
        return out;
    }
    u = glm::normalize(glm::cross(v, w));
    w = glm::normalize(w);
    v = glm::cross(w, u);
    for (const glm::dvec3& q : p) {
        const glm::dvec3 rel = q - o;
        if (std::fabs(glm::dot(rel, w)) > kOffPlane) {
            ev.Warn(loc,
                    "polygon: its points are not in one plane; it is ignored (as POV-Ray "
                    "does)");
            return scene::Polygon{};
        }
        out.points.emplace_back(glm::dot(rel, u), glm::dot(rel, v));
    }
    out.origin = o;
    out.axisU = u;
    out.axisV = v;
    return out;
}

}  // namespace nsc::lang
