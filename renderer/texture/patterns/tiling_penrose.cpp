// tiling 25, 26 and 27: POV-Ray 3.7's Penrose tilings, centred on the origin. The point is
// folded into one tenth of the plane by the pattern's five-fold symmetry, scaled down by the
// inflation factor to the depth where it lies in the central tile, then followed back up
// through the deflation rules (each tile is cut into smaller tiles of its kinds, phi times
// smaller) to the tile it lies in at unit size. 26 is P2 (kites in [1/2, 1], darts in
// [0, 1/2]), 27 is P3 (wide rhombi in [1/2, 1], narrow ones in [0, 1/2]), 25 is P1 (the three
// pentagon kinds, the star, the boat and the diamond, a sixth of [0, 1] each). The distances
// to the edges are POV-Ray's, with its empirical factors 4.46 and 5.55, to the bit.
#include <algorithm>
#include <cmath>

#include "renderer/texture/patterns/tiling_geometry.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

using namespace tiling;
using std::fabs;
using std::max;
using std::min;

constexpr double kOriginEpsilon = 1e-10;  // POV-Ray's EPSILON: the centre itself is 1

double Max3(double a, double b, double c) {
    return max(a, max(b, c));
}

// The fold into the wedge between the +x axis and 36 degrees: a mirror in x, then a turn by
// 72 or 144 degrees for the points beyond 36 degrees, and the mirror again.
void FoldToWedge(double& x, double& z, double r) {
    z = fabs(z);
    if (x < r * kCos36) {
        const double s = x < r * kCos108 ? kSin144 : kSin72;
        const double c = x < r * kCos108 ? kCos144 : kCos72;
        const double tx = x * c + z * s;
        const double tz = z * c - x * s;
        x = tx;
        z = fabs(tz);
    }
}

// --- P2 and P3: half kites and half darts (the rhombi are read off the same triangles) ---

double HalfDart(double px, double pz, int depth, bool rhombs);

double HalfKite(double px, double pz, int depth, bool rhombs) {
    double x = px;
    double z = fabs(pz);
    if (depth > 0) {
        if (z < (x - kInvPhi) * kTan144) return HalfDart(x * kPhi, z * kPhi, depth - 1, rhombs);
        x -= kCos36;
        z -= kSin36;
        const double tx = x * kCos108 - z * kSin108;
        const double tz = z * kCos108 + x * kSin108;
        return HalfKite(tx * kPhi, tz * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        if (z < (x - kInvPhi) * kTan72) {
            const double d1 = fabs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
            const double d2 = fabs(kSin108 * (x - 1) - kCos108 * z) * 5.55;
            return Max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kEpsilon);
        }
        const double d1 = fabs(z) * 5.55;
        const double d2 = fabs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
        return min(Max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kEpsilon);
    }
    const double d1 = fabs(kSin36 * x - kCos36 * z) * 4.46;
    const double d2 = fabs(kSin108 * (x - 1) - kCos108 * z) * 4.46;
    return min(Max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kEpsilon);
}

double HalfDart(double px, double pz, int depth, bool rhombs) {
    double x = px;
    double z = fabs(pz);
    if (depth > 0) {
        if (z < (x - kInvPhi) * kTan108) {
            const double tx = x * kCos36 + z * kSin36;
            const double tz = z * kCos36 - x * kSin36;
            return HalfKite(tx * kPhi, tz * kPhi, depth - 1, rhombs);
        }
        x -= 1;
        const double tx = x * kCos144 + z * kSin144;
        const double tz = z * kCos144 - x * kSin144;
        return HalfDart(tx * kPhi, tz * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        const double d1 = fabs(kSin36 * x - kCos36 * z) * 5.55;
        const double d2 = fabs(kSin144 * (x - 1) - kCos144 * z) * 5.55;
        return min(Max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kEpsilon);
    }
    const double d1 = fabs(z) * 4.46;
    const double d2 = fabs(kSin144 * (x - 1) - kCos144 * z) * 4.46;
    return Max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kEpsilon);
}

// --- P1: pentagons, stars, boats and diamonds ---

double Pentagon1(double px, double pz, int depth);
double Pentagon2(double px, double pz, int depth, bool insideQuad);
double Pentagon3(double px, double pz, int depth, bool insideWedge);
double Star(double px, double pz, int depth);
double Boat(double px, double pz, int depth, bool insideWedge);
double Diamond(double px, double pz, int depth, bool sideA);

void FoldPentagon(double& x, double& z) {
    FoldToWedge(x, z, std::sqrt(x * x + z * z));
}

double PentagonDistance(double x) {
    return fabs(x - 0.5 / kTan36) * 5.55 * kInvPhi;
}

double Pentagon1(double px, double pz, int depth) {
    double x = px;
    double z = fabs(pz);
    FoldPentagon(x, z);
    if (depth > 0) {
        if (z < (x - 0.5 / kTan36) * kTan54 + 0.5) {
            const double tx = x - 0.5 / kTan36 - kInvPhi * 0.5 * kCos72 / kSin36;
            return Pentagon2(tx * kPhi, z * kPhi, depth - 1, false);
        }
        const double tx = x * kCos36 + z * kSin36;
        const double tz = z * kCos36 - x * kSin36;
        return Star(tx * kPhi, tz * kPhi, depth - 1);
    }
    const double d = PentagonDistance(x);
    return min(max(1.0 / 6 - d / 6, 0.0), 1.0 / 6 - kEpsilon);
}

double Pentagon2(double px, double pz, int depth, bool insideQuad) {
    const double x = px;
    const double z = fabs(pz);
    if (depth == 0) {
        double fx = x, fz = z;
        FoldPentagon(fx, fz);
        const double d = PentagonDistance(fx);
        return min(max(2.0 / 6 - d / 6, 1.0 / 6 + kEpsilon), 2.0 / 6 - kEpsilon);
    }
    if (insideQuad) {
        if (z < (x - kInvSqrPhi * 0.5 / kSin36) * kTan54)
            return Pentagon1((x - 0.5 / kSin36) * kPhi, z * kPhi, depth - 1);
        if (z < (x - kInvSqrPhi * 0.5 / kSin36) * kTan162)
            return Diamond((-x) * kPhi, z * kPhi, depth - 1, true);
        const double tx = x * kCos108 - z * kSin108 + kInvPhi * 0.5 / kSin36;
        const double tz = z * kCos108 + x * kSin108;
        return Pentagon2(tx * kPhi, tz * kPhi, depth - 1, true);
    }
    if (z < (x + 0.5 / kSin36) * kTan18) {
        const double tx = x + 0.5 / kSin36 - kInvSqrPhi * 0.5 / kSin36;
        return Diamond(tx * kPhi, z * kPhi, depth - 1, false);
    }
    const double tx = -(x * kCos36 + z * kSin36) - kCos72 * 0.5 / kSin36;
    const double tz = (z * kCos36 - x * kSin36) - kSin72 * 0.5 / kSin36;
    return Pentagon3(tx * kPhi, tz * kPhi, depth - 1, false);
}

double Pentagon3(double px, double pz, int depth, bool insideWedge) {
    const double x = px;
    const double z = fabs(pz);
    if (depth == 0) {
        double fx = x, fz = z;
        FoldPentagon(fx, fz);
        const double d = PentagonDistance(fx);
        return min(max(3.0 / 6 - d / 6, 2.0 / 6 + kEpsilon), 3.0 / 6 - kEpsilon);
    }
    if (insideWedge && (x > kInvSqrPhi * 0.5 * kCos72 / kSin36)) {
        const double tx = -(x - kInvSqrPhi * 0.5 * kCos72 / kSin36 - kInvPhi * 0.5 / kTan36);
        return Pentagon2(tx * kPhi, z * kPhi, depth - 1, true);
    }
    if (!insideWedge && (x < 0.5 * kCos108 / kSin36)) {
        const double tx = x * kCos144 + z * kSin144 - 0.5 / kSin36;
        const double tz = z * kCos144 - x * kSin144;
        return Pentagon2(tx * kPhi, tz * kPhi, depth - 1, false);
    }
    if (!insideWedge && (z > (x - kInvSqrPhi * 0.5 / kSin36) * kTan126)) {
        const double tx = -(x * kCos36 - z * kSin36) - kCos72 * 0.5 / kSin36;
        const double tz = (z * kCos36 + x * kSin36) - kSin72 * 0.5 / kSin36;
        return Pentagon3(tx * kPhi, tz * kPhi, depth - 1, false);
    }
    return Boat(x * kPhi, z * kPhi, depth - 1, insideWedge);
}

double StarPointDistance(double x, double z) {
    return fabs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInvPhi;
}

double Star(double px, double pz, int depth) {
    const double x = px;
    const double z = fabs(pz);
    if (depth > 0) {
        if (x < kInvPhi * 0.5 / kTan36) return Pentagon1(x * kPhi, z * kPhi, depth - 1);
        const double tx = -(x - kInvPhi / kTan36);
        return Pentagon3(tx * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = StarPointDistance(x, z);
    return min(max(4.0 / 6 - d / 6, 3.0 / 6 + kEpsilon), 4.0 / 6 - kEpsilon);
}

double Boat(double px, double pz, int depth, bool insideWedge) {
    double x = px;
    double z = fabs(pz);
    if (depth > 0) {
        if (insideWedge && (x > kPhi * 0.5 * kCos108 / kSin36))
            return Pentagon1((-x) * kPhi, z * kPhi, depth - 1);
        double tx = x, tz = z;
        if (!insideWedge) {
            tx = x * kCos72 - z * kSin72;
            tz = z * kCos72 + x * kSin72;
        }
        tx += 0.5 / kSin36;
        return Pentagon3(tx * kPhi, tz * kPhi, depth - 1, true);
    }
    const double d1 = fabs(x - kInvPhi * 0.5 * kCos72 / kSin36) * 5.55 * kInvPhi;
    x = -x;
    FoldPentagon(x, z);
    const double d2 = StarPointDistance(x, z);
    return min(Max3(5.0 / 6 - d1 / 6, 5.0 / 6 - d2 / 6, 4.0 / 6 + kEpsilon), 5.0 / 6 - kEpsilon);
}

double Diamond(double px, double pz, int depth, bool sideA) {
    const double x = px;
    const double z = fabs(pz);
    if (depth > 0) {
        if (sideA) return Pentagon1(x * kPhi, z * kPhi, depth - 1);
        return Pentagon3(x * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = fabs(kSin18 * (x + kInvPhi * 0.5 / kSin36) - kCos18 * z) * 5.55 * kInvPhi;
    return min(max(6.0 / 6 - d / 6, 5.0 / 6 + kEpsilon), 6.0 / 6 - kEpsilon);
}

}  // namespace

double PenroseValue(double px, double pz, bool rhombs) {
    double x = px, z = pz;
    const double r = std::sqrt(x * x + z * z);
    if (r <= kOriginEpsilon) return 1.0;
    FoldToWedge(x, z, r);
    if (rhombs) {
        x *= kInvPhi;
        z *= kInvPhi;
    }
    // The depth at which the point lies in the central star (two deflations per step, so
    // that the central tiles keep their orientation; an odd step is turned back by 36 degrees).
    const double dist = fabs(kSin108 * x - kCos108 * z) / kCos18;
    int depth = max(0, static_cast<int>(std::ceil(std::log(dist) / std::log(kSqrPhi))));
    x *= std::pow(kInvSqrPhi, depth);
    z *= std::pow(kInvSqrPhi, depth);
    if (depth % 2) {
        const double tx = x * kCos36 + z * kSin36;
        const double tz = z * kCos36 - x * kSin36;
        x = tx;
        z = fabs(tz);
    }
    return HalfKite(x, z, depth * 2, rhombs);
}

double PenrosePentagonsValue(double px, double pz) {
    double x = px, z = pz;
    const double r = std::sqrt(x * x + z * z);
    if (r <= kOriginEpsilon) return 1.0;
    FoldToWedge(x, z, r);
    const double dist = x * 2 * kTan36;
    const int depth =
        max(0, static_cast<int>(std::ceil(std::log(dist) / std::log(kSqrPhi * kSqrPhi))));
    x *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
    z *= std::pow(kInvSqrPhi * kInvSqrPhi, depth);
    return Pentagon1(x, z, depth * 4);
}

}  // namespace nsc::texture::patterns
