// lemon { BASE, BASE_RADIUS, APEX, APEX_RADIUS, INNER_RADIUS [open] [sturm] }: POV-Ray's
// lemon. The inner radius is raised, with POV-Ray's warning, when its circle cannot reach both
// rims.
#include <cmath>
#include <cstdio>
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

scene::Shape BuildLemon(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Lemon l;
    l.base = ReadCheckedPoint(ev, r, "the lemon base point", "lemon: ", "the base point");
    l.baseRadius = ReadCheckedFloat(ev, r, "the lemon base radius", "lemon: the base radius");
    const SourceLoc apexAt = r.HereLoc();
    l.apex = ReadCheckedPoint(ev, r, "the lemon apex point", "lemon: ", "the apex point");
    l.apexRadius = ReadCheckedFloat(ev, r, "the lemon apex radius", "lemon: the apex radius");
    l.innerRadius = ReadCheckedFloat(ev, r, "the lemon inner radius", "lemon: the inner radius");
    const double len = glm::length(l.apex - l.base);
    if (!(len > 1e-10)) ev.Fail(apexAt, "lemon: base and apex are the same point (degenerate)");
    if (l.baseRadius < 0 || l.apexRadius < 0 || l.innerRadius < 0)
        ev.Fail(apexAt, "lemon: the radii must not be negative");
    // The smallest radius of a circle through both rims (lengths over the axis length).
    const double a = l.baseRadius / len, b = l.apexRadius / len;
    const double low =
        std::sqrt(a * a * a * a - 2 * a * a * (b * b - 1) + (b * b + 1) * (b * b + 1)) / 2;
    if (l.innerRadius / len < low) {
        l.innerRadius = low * len;
        char text[64];
        std::snprintf(text, sizeof text, "%g", l.innerRadius);
        ev.Warn(loc, std::string("lemon: the inner (last) radius is too small; the smallest is ") +
                         text + ", used instead");
    }
    for (bool more = true; more;) {
        more = false;
        if (r.AcceptKeyword("open")) l.open = more = true;
        if (r.AcceptKeyword("sturm")) more = true;  // the quartic is always solved robustly
    }
    return l;
}

}  // namespace nsc::lang
