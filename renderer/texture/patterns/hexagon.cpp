// hexagon: three colours of hexagons tiling the x-z plane (POV-Ray's 6 x 6 grid of half
// triangles), as 0, 1 or 2.
#include <cmath>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double HexagonValue(const glm::dvec3& p) {
    constexpr double kHalfWidth = 0.5;
    constexpr double kRowHeight = 0.866025404;  // POV-Ray's rounded sqrt(3)/2
    const double x = std::fabs(p.x);
    const double z = p.z < 0.0 ? 5.196152424 - std::fabs(p.z) : p.z;  // no mirror across x
    double xs = x / kHalfWidth;
    double zs = z / kRowHeight;
    xs -= std::floor(xs / 6.0) * 6.0;
    zs -= std::floor(zs / 6.0) * 6.0;
    // POV-Ray's FLOOR: truncation, one less for negatives (xs and zs are >= 0 here).
    const int xm = static_cast<int>(std::floor(xs)) % 6;
    const int zm = static_cast<int>(std::floor(zs)) % 6;

    switch (xm) {
        case 0:
        case 5: {
            static constexpr double kColour[6] = {0, 1, 1, 2, 2, 0};
            return kColour[zm];
        }
        case 2:
        case 3: {
            static constexpr double kColour[6] = {2, 2, 0, 0, 1, 1};
            return kColour[zm];
        }
        default: {  // 1 and 4: blocks split along a diagonal
            double xl = xs - xm;
            const double zl = zs - zm;
            if ((xm + zm) % 2 == 1) xl = 1.0 - xl;
            if (xl == 0.0) xl = 0.0001;
            const bool below = (zl / xl) < 1.0;
            static constexpr double kBelow[6] = {0, 2, 1, 0, 2, 1};
            static constexpr double kAbove[6] = {2, 1, 0, 2, 1, 0};
            return below ? kBelow[zm] : kAbove[zm];
        }
    }
}

}  // namespace nsc::texture::patterns
