// ovus { BOTTOM_RADIUS, TOP_RADIUS }: POV-Ray's egg. The spindle that joins the spheres is
// placed by the renderer (renderer/shapes/ovus.cpp); here the radii are checked.
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

scene::Shape BuildOvus(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Ovus o;
    const SourceLoc at = r.HereLoc();
    o.bottomRadius = ReadCheckedFloat(ev, r, "the ovus bottom radius", "ovus: the bottom radius");
    o.topRadius = ReadCheckedFloat(ev, r, "the ovus top radius", "ovus: the top radius");
    // POV-Ray rejects negative radii; a zero one would divide by zero where the spindle is
    // placed.
    if (!(o.bottomRadius > 0) || !(o.topRadius > 0))
        ev.Fail(at, "ovus: both radii must be positive");
    if (o.topRadius >= 2 * o.bottomRadius)
        ev.Warn(loc,
                "ovus: the top radius is at least twice the bottom radius; the ovus is then its "
                "top sphere alone (as POV-Ray substitutes a sphere)");
    return o;
}

}  // namespace nsc::lang
