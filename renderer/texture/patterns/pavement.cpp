// pavement: the x-z plane paved with pavers made of number_of_tiles cells (triangles, squares
// or hexagons), POV-Ray 3.7's (J. Grimbert's). The point's cell in one period of the paving
// is looked up in the paver tables (pavement_tables.h): which sides and corners of the cell
// are the paver's edge. The value is 0 inside a paver and rises to 1 at its edge, over half a
// cell (a third of a triangle's height); `interior` shapes its inner corners and `exterior`
// its outer ones (0 sharp, 1 cut, 2 rounded; the hexagon pavement has no exterior, as in
// POV-Ray), `form` the outer corners where a cell's two edges meet. The operations are
// POV-Ray's, in its order, so that the values agree to the bit.
#include <algorithm>
#include <cmath>

#include "renderer/texture/patterns/pavement_tables.h"
#include "renderer/texture/patterns/tiling_geometry.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

using namespace pavement;
using std::fabs;
using std::max;
using std::min;
using std::sqrt;
using tiling::kSqrt3;
using tiling::kSqrt3Half;

// What the pavement functions read of the pattern, exterior, interior and form reduced as
// POV-Ray reads them.
struct Paving {
    int pavementTiles, pavementNumber, pavementExterior, pavementInterior, pavementForm;
};

// C's remainder lifted into [0, n) (POV-Ray's `v %= n; if (v < 0) v += n;`).
long Mod(long v, long n) {
    v %= n;
    if (v < 0) v += n;
    return v;
}

// --- triangle cells: shared by the triangle and the hexagon pavements ---

// The point's triangle in the grid of unit triangles (x along a side, z up the height): its
// coordinates (xv, zv) in the grid, and the point folded into an upright triangle with
// corners (0, 0), (1, 0) and (1/2, sqrt(3)/2).
struct TriangleCell {
    long xv, zv;
    double x, z;
};

TriangleCell FoldTriangleCell(double px, double pz) {
    TriangleCell c;
    c.x = px;
    c.z = pz;
    c.xv = static_cast<long>(std::floor(c.x));
    c.zv = static_cast<long>(std::floor(c.z / kSqrt3));
    c.x -= c.xv;
    c.z -= kSqrt3 * c.zv;
    c.zv *= 2;
    c.xv *= 2;
    if (c.z > kSqrt3Half) {
        c.z -= kSqrt3Half;
        if (c.x > 0.5) {
            c.x -= 0.5;
            c.xv++;
        } else {
            c.x += 0.5;
            c.xv--;
        }
        c.zv++;
    }
    if ((c.x == 0.0) || (c.z / c.x > kSqrt3)) {
        c.z = kSqrt3Half - c.z;
        c.x = 0.5 - c.x;
        c.xv--;
    }
    if ((c.x == 1.0) || (c.z / (1.0 - c.x) > kSqrt3)) {
        c.z = kSqrt3Half - c.z;
        c.x = 1.5 - c.x;
        c.xv++;
    }
    return c;
}

// The edges of the paver the cell lies on: the nearest, as 1 on it falling to 0 a third of
// the height in.
double TriangleEdges(unsigned how, double x, double z) {
    double value = 0.0;
    if (how & 0x01) value = max(value, 1.0 - (fabs(kSqrt3 * x - z) * kSqrt3));
    if (how & 0x02) value = max(value, 1.0 - (fabs(kSqrt3 * (1.0 - x) - z) * kSqrt3));
    if (how & 0x04) value = max(value, 1.0 - (z * 2.0 * kSqrt3));
    return value;
}

// The inner corners at the cell's three vertices: a vertex whose two sides are no edge of
// the paver (or one a hexagon's table forces) gets the corner of the edges meeting there.
double TriangleInterior(unsigned how, int interior, double x, double z, double value) {
    const bool top = ((how & 0x83) == 0x00) || ((how & 0x4000) == 0x4000);
    const bool left = ((how & 0x85) == 0x00) || ((how & 0x2000) == 0x2000);
    const bool right = ((how & 0x86) == 0x00) || ((how & 0x1000) == 0x1000);
    switch (interior) {
        case 1: {
            const double d1 = (1.0 - (fabs(kSqrt3 * z + x)));
            const double d2 = (1.0 - (fabs(kSqrt3 * z - x + 1.0)));
            const double d3 = (1.0 - (x * 2.0));
            if (top && (d1 < 0) && (d2 < 0)) {
                const double a = (3.0 / 2.0 * (fabs(kSqrt3 * z + x)) - 2.0);
                const double b = (3.0 / 2.0 * (fabs(kSqrt3 * z - x + 1.0)) - 2.0);
                value = max(value, min(a, b));
            }
            if (left && (d1 > 0) && (d3 > 0)) {
                const double a = (1.0 - 3.0 / 2.0 * (fabs(kSqrt3 * z + x)));
                const double b = (1.0 - (x * 3.0));
                value = max(value, min(a, b));
            }
            if (right && (d3 < 0) && (d2 > 0)) {
                const double a = (1.0 - 3.0 / 2.0 * (fabs(kSqrt3 * z - x + 1.0)));
                const double b = ((x * 3.0) - 2.0);
                value = max(value, min(a, b));
            }
            break;
        }
        case 2: {
            auto round = [&](double dx, double dz) {
                value = max(value, 1.0 - (sqrt((dx * dx + dz * dz)) * 3.0));
            };
            if (top) round(x - 0.5, z - kSqrt3Half);
            if (left) round(x, z);
            if (right) round(x - 1.0, z);
            break;
        }
        case 0:
            if (top) value = max(value, 1.0 - ((kSqrt3Half - z) * 2.0 * kSqrt3));
            if (left) value = max(value, 1.0 - (fabs(kSqrt3 * x + z) * kSqrt3));
            if (right) value = max(value, 1.0 - (fabs(kSqrt3 * (x - 1.0) - z) * kSqrt3));
            break;
        default:  // POV-Ray draws no inner corners for another interior
            break;
    }
    return value;
}

// The outer corners of a triangle pavement's cell whose two sides are both edges (POV-Ray
// has this for the triangle pavement only). The value replaces what came before.
double TriangleExterior(unsigned how, int exterior, double x, double z, double value) {
    const double cx = x - 0.5;
    const double cz = z - kSqrt3Half / 3.0;
    if (exterior == 2) {
        const double d1 = (1.0 - (fabs(kSqrt3 * z + x)));
        const double d2 = (1.0 - (fabs(kSqrt3 * z - x + 1.0)));
        const double d3 = (1.0 - (x * 2.0));
        if ((((how & 0x03) == 0x03) && (d1 <= 0.0) && (d2 <= 0.0)) ||
            (((how & 0x06) == 0x06) && (d2 >= 0.0) && (d3 <= 0.0)) ||
            (((how & 0x05) == 0x05) && (d1 >= 0.0) && (d3 >= 0.0)))
            value = min(1.0, 2 * kSqrt3 * sqrt(cx * cx + cz * cz));
    } else if (exterior == 1) {
        const double d1 = (1.0 - (fabs(kSqrt3 * x - z) * kSqrt3));
        const double d2 = (1.0 - (fabs(kSqrt3 * (1.0 - x) - z) * kSqrt3));
        const double d3 = (1.0 - (z * 2.0 * kSqrt3));
        if (((how & 0x03) == 0x03) && (d1 >= 0.0) && (d2 >= 0.0))
            value = min(1.0, fabs(cz * 2.0 * kSqrt3));
        if (((how & 0x06) == 0x06) && (d2 >= 0.0) && (d3 >= 0.0))
            value = min(1.0, fabs(kSqrt3 * cx - cz) * kSqrt3);
        if (((how & 0x05) == 0x05) && (d1 >= 0.0) && (d3 >= 0.0))
            value = min(1.0, fabs(kSqrt3 * cx + cz) * kSqrt3);
    }
    return value;
}

// The form of the cell's outer corners (form 1 cut, 2 rounded): where it applies, it is the
// value.
double TriangleForm(unsigned how, int form, double x, double z, double value) {
    const double d1 = (1.0 - (fabs(kSqrt3 * z + x)));
    const double d2 = (1.0 - (fabs(kSqrt3 * z - x + 1.0)));
    const double d3 = (1.0 - (x * 2.0));
    // The six corner pieces: the bits that mark them and the thirds of the cell they hold.
    const bool c120 = ((how & 0x120) == 0x120) && (d1 < 0) && (d2 < 0);
    const bool c140 = ((how & 0x140) == 0x140) && (d1 > 0) && (d3 > 0);
    const bool c210 = ((how & 0x210) == 0x210) && (d1 < 0) && (d2 < 0);
    const bool c240 = ((how & 0x240) == 0x240) && (d3 < 0) && (d2 > 0);
    const bool c410 = ((how & 0x410) == 0x410) && (d1 > 0) && (d3 > 0);
    if (form == 2) {
        auto round = [](double dx, double dz) {
            const double v = 2.0 * kSqrt3 * (sqrt(dx * dx + dz * dz) - kSqrt3 / 3.0);
            return min(max(v, 0.0), 1.0);
        };
        if (c120) return round(x, z);
        if (c140) return round(x - 0.5, z - kSqrt3Half);
        if (c210) return round(x - 1.0, z);
        if (c240) return round(x - 0.5, z - kSqrt3Half);
        if (c410) return round(x - 1.0, z);
        if (((how & 0x420) == 0x420) && (d3 < 0) && (d2 > 0)) return round(x, z);
    } else if (form == 1) {
        if (c120) return min(-d1 * 2, 1.0);
        if (c140) return min(d1 * 2, 1.0);
        if (c210) return min(-d2 * 2, 1.0);
        if (c240) return min(d2 * 2, 1.0);
        if (c410) return min(d3 * 2, 1.0);
        if (((how & 0x420) == 0x420) && (d2 > 0) && (d3 < 0)) return min(-d3 * 2, 1.0);
    }
    return value;
}

// --- the tables' periods: which entry a cell of the grid reads ---

unsigned TriangleHow(const Paving& pattern, long xv, long zv) {
    const int n = pattern.pavementNumber - 1;
    switch (pattern.pavementTiles) {
        case 6: {
            long lng = 0;
            switch (n) {
                case 0:
                case 1:
                case 9:
                    xv = Mod(xv + 5 * zv, 6);
                    zv = 0;
                    break;
                case 2:
                case 10:
                case 11:
                    zv &= 0x01;
                    xv = Mod(xv + 3 * zv, 6);
                    break;
                case 3:
                    xv = Mod(xv + 14 * (Mod(zv, 6) / 2), 6);
                    lng = 6;
                    zv &= 0x01;
                    break;
                case 4:
                case 8:
                    xv = Mod(xv + 8 * (Mod(zv, 6) / 2), 6);
                    lng = 6;
                    zv &= 0x01;
                    break;
                case 5:
                    xv = Mod(xv, 6);
                    lng = 6;
                    zv &= 0x01;
                    break;
                default:  // 6 and 7
                    xv -= Mod(zv, 12) / 3;
                    xv &= 3;
                    lng = 4;
                    zv = Mod(zv, 3);
                    break;
            }
            return kTriHexagon[n][xv + zv * lng];
        }
        case 5:
            if (n == 3) {
                zv = Mod(zv, 10);
                xv = Mod(xv + 3 * zv, 10);
            } else {
                zv &= 0x01;
                xv = Mod(xv + 5 * zv, 10);
            }
            return kTriPentagon[n][xv];
        case 4:
            zv &= 0x03;
            xv += zv;
            xv &= 0x03;
            zv &= 0x01;
            return kTriTetragon[n][xv + zv * 4];
        case 3:
            zv &= 0x01;
            return kTriTrigon[n][Mod(xv + 3 * zv, 6)];
        case 2:
            return 0x166;
        default:
            return 0x07;
    }
}

unsigned HexagonHow(const Paving& pattern, long xv, long zv) {
    const int n = pattern.pavementNumber - 1;
    switch (pattern.pavementTiles) {
        case 5: {
            // 60 triangles (ten hexagons) per period: rows of six, shifted by the column.
            switch (n) {
                case 1:
                case 4:
                case 9:
                    zv -= 2 * (Mod(xv, 30) / 6);
                    break;
                case 7:
                    zv -= 7 * (Mod(xv, 60) / 3);
                    return kHexPentagon[n][Mod(xv, 3) + 3 * Mod(zv, 20)];
                case 8:
                case 10:
                case 13:
                case 14:
                case 15:
                case 17:
                case 20:
                case 21:
                    zv += 2 * (Mod(xv, 30) / 6);
                    break;
                case 11:
                case 16:
                    zv -= 6 * (Mod(xv, 30) / 6);
                    break;
                case 12:
                case 18:
                    zv += 6 * (Mod(xv, 30) / 6);
                    break;
                default:  // 0, 2, 3, 5, 6 and 19
                    break;
            }
            return kHexPentagon[n][Mod(xv, 6) + 6 * Mod(zv, 10)];
        }
        case 4:
            switch (n) {
                case 0:
                    zv &= 0x07;
                    break;
                case 1:
                    zv += 2 * (Mod(xv, 12) / 6);
                    break;
                case 2:
                    zv &= 0x01;
                    return kHexTetragon[n][Mod(xv, 12) + 12 * zv];
                case 6:
                    return kHexTetragon[n][Mod(xv, 12) + 12 * Mod(zv, 4)];
                default:  // 3, 4 and 5
                    zv -= 2 * (Mod(xv, 24) / 6);
                    break;
            }
            return kHexTetragon[n][Mod(xv, 6) + 6 * Mod(zv, 8)];
        case 3:
            switch (n) {
                case 1:
                    zv += 2 * (Mod(xv, 18) / 6);
                    break;
                case 2:
                    zv &= 0x01;
                    return kHexTrigon[n][Mod(xv, 18) + 18 * zv];
                default:
                    break;
            }
            return kHexTrigon[n][Mod(xv, 6) + 6 * Mod(zv, 6)];
        case 2:
            zv &= 0x01;
            return kHexDigon[n][Mod(xv, 6) + 6 * zv];
        default:
            zv &= 0x01;
            return kHexMonogon[n][Mod(xv + 3 * zv, 6)];
    }
}

unsigned SquareHow(const Paving& pattern, long xv, long zv) {
    const int n = pattern.pavementNumber - 1;
    switch (pattern.pavementTiles) {
        case 6: {
            long lng = 0;
            switch (n) {
                case 0:
                case 1:
                case 2:
                case 3:
                case 5:
                case 6:
                case 8:
                case 9:
                    xv = Mod(xv, 6);
                    zv &= 0x01;
                    lng = 6;
                    break;
                case 4:
                case 7:
                case 19:
                case 20:
                    zv = Mod(zv, 6);
                    xv = Mod(xv + 5 * zv, 6);
                    break;
                case 11:
                case 18:
                case 27:
                    zv = Mod(zv, 6);
                    xv = Mod(xv + zv, 6);
                    break;
                case 10:
                case 12:
                case 21:
                case 22:
                case 24:
                case 25:
                case 26:
                    lng = 4;
                    xv &= 0x03;
                    zv = Mod(zv, 3);
                    break;
                case 13:
                case 32:
                    lng = 3;
                    zv &= 0x03;
                    xv = Mod(xv, 3);
                    break;
                case 14:
                    lng = 3;
                    zv = Mod(zv, 6);
                    xv += 2 * (zv / 2);
                    zv &= 0x01;
                    xv = Mod(xv, 3);
                    break;
                case 15:
                    lng = 2;
                    xv = Mod(xv, 6);
                    zv += (xv / 2);
                    xv &= 0x01;
                    zv = Mod(zv, 3);
                    break;
                case 16:
                case 17:
                    lng = 6;
                    zv = Mod(zv, 12);
                    xv += zv / 2;
                    zv &= 0x01;
                    xv = Mod(xv, 6);
                    break;
                case 23:
                case 28:
                    lng = 6;
                    zv = Mod(zv, 12);
                    xv += 4 * (zv / 2);
                    zv &= 0x01;
                    xv = Mod(xv, 6);
                    break;
                case 29:
                case 30:
                    lng = 6;
                    zv &= 0x03;
                    xv += 3 * (zv / 2);
                    zv &= 0x01;
                    xv = Mod(xv, 6);
                    break;
                case 31:
                    zv = Mod(zv, 3);
                    xv = Mod(xv + 4 * zv, 6);
                    break;
                case 33:
                    zv = Mod(zv, 12);
                    xv = Mod(xv + 7 * zv, 12);
                    break;
                default:  // 34
                    lng = 4;
                    zv = Mod(zv, 6);
                    xv += 2 * (zv / 3);
                    xv &= 0x03;
                    zv = Mod(zv, 3);
                    break;
            }
            return kHexagon[n][xv + zv * lng];
        }
        case 5:
            switch (n) {
                case 0:
                case 1:
                    xv = Mod(xv, 5);
                    zv &= 0x01;
                    break;
                case 2:
                case 9:
                case 10:
                    zv = Mod(zv, 10);
                    xv = Mod(xv + (n == 10 ? 4 : 3) * (zv / 2), 5);
                    zv &= 0x01;
                    break;
                case 3:
                case 4:
                    zv = Mod(zv, 5);
                    xv = Mod(xv + 2 * zv, 5);
                    zv = 0;
                    break;
                default: {  // 5 to 8 and 11: ten cells in a row, the rows shifted
                    const long shift = n == 11 ? 8 : n == 7 ? 3 : 1;
                    zv = Mod(zv, 10);
                    xv = Mod(xv + shift * zv, 10);
                    zv = 0;
                    break;
                }
            }
            return kPentagon[n][xv + zv * 5];
        case 4:
            return kTetragon[n][(xv & 0x03) + (zv & 0x03) * 4];
        case 3:
            return kTrigon[n][Mod(xv, 3) + (zv & 0x01) * 3];
        case 2:
            return kDigon[zv & 0x01];
        default:
            return 0x0F;
    }
}

// --- the three pavements ---

double TrianglePavement(double px, double pz, const Paving& pattern) {
    const TriangleCell c = FoldTriangleCell(px, pz);
    const unsigned how = TriangleHow(pattern, c.xv, c.zv);
    double value = TriangleEdges(how, c.x, c.z);
    value = TriangleInterior(how, pattern.pavementInterior, c.x, c.z, value);
    value = TriangleExterior(how, pattern.pavementExterior, c.x, c.z, value);
    return TriangleForm(how, pattern.pavementForm, c.x, c.z, value);
}

double HexagonPavement(double px, double pz, const Paving& pattern) {
    const TriangleCell c = FoldTriangleCell(px, pz);
    const unsigned how = HexagonHow(pattern, c.xv, c.zv);
    double value = TriangleEdges(how, c.x, c.z);
    value = TriangleInterior(how, pattern.pavementInterior, c.x, c.z, value);
    return TriangleForm(how, pattern.pavementForm, c.x, c.z, value);
}

double SquarePavement(double px, double pz, const Paving& pattern) {
    double x = px, y = pz;
    const long zv = static_cast<long>(std::floor(y));
    const long xv = static_cast<long>(std::floor(x));
    const unsigned how = SquareHow(pattern, xv, zv);
    x -= std::floor(x);
    y -= std::floor(y);
    double value = 0.0;
    // form: the cell's outer corner, where two edges of the paver meet, decides the value.
    switch (pattern.pavementForm) {
        case 2: {
            auto round = [](double a, double b) {
                return min(fabs(sqrt(a * a + b * b) - 1.0), 1.0);
            };
            if ((how & 0x16) == 0x16) return round(2 * x, 2 - 2 * y);
            if ((how & 0x2C) == 0x2C) return round(2 - 2 * x, 2 - 2 * y);
            if ((how & 0x49) == 0x49) return round(2 - 2 * x, 2 * y);
            if ((how & 0x83) == 0x83) return round(2 * x, 2 * y);
            break;
        }
        case 1:
            if ((how & 0x16) == 0x16) return min(fabs(2 * x - 2 * y + 1.0), 1.0);
            if ((how & 0x2C) == 0x2C) return min(fabs((2 - 2 * y) - 2 * x + 1.0), 1.0);
            if ((how & 0x49) == 0x49) return min(fabs(2 * y - 2 * x + 1.0), 1.0);
            if ((how & 0x83) == 0x83) return min(fabs(2 * x - (2 - 2 * y) + 1.0), 1.0);
            break;
        case 0: {
            // The corner stays square: the farther of its two edges, or the inside.
            auto square = [](double a1, double a2, double b1, double b2) {
                return max(max(a1, a2), min(b1, b2));
            };
            if ((how & 0x16) == 0x16) return square(2 * x - 1, 1 - 2 * y, 1 - 2 * x, 2 * y - 1);
            if ((how & 0x2C) == 0x2C) return square(1 - 2 * x, 1 - 2 * y, 2 * x - 1, 2 * y - 1);
            if ((how & 0x49) == 0x49) return square(1 - 2 * x, 2 * y - 1, 2 * x - 1, 1 - 2 * y);
            if ((how & 0x83) == 0x83) return square(2 * x - 1, 2 * y - 1, 1 - 2 * x, 1 - 2 * y);
            break;
        }
        default:
            break;
    }
    // The edges: 0 at the cell's middle line, 1 on the side.
    if (how & 0x01) value = max(value, 2 * y - 1);
    if (how & 0x02) value = max(value, 2 * x - 1);
    if (how & 0x04) value = max(value, 1 - 2 * y);
    if (how & 0x08) value = max(value, 1 - 2 * x);
    // The inner corners.
    switch (pattern.pavementInterior) {
        case 2: {
            auto round = [&](double a, double b) { value = max(value, 1.0 - sqrt(a * a + b * b)); };
            if (how & 0x40) round(2 - 2 * x, 2 * y);
            if (how & 0x80) round(2 * x, 2 * y);
            if (how & 0x10) round(2 * x, 2 - 2 * y);
            if (how & 0x20) round(2 - 2 * x, 2 - 2 * y);
            break;
        }
        case 1: {
            auto cut = [&](double a, double b) { value = max(value, 1.0 - (a + b)); };
            if (how & 0x40) cut(2 - 2 * x, 2 * y);
            if (how & 0x80) cut(2 * x, 2 * y);
            if (how & 0x10) cut(2 * x, 2 - 2 * y);
            if (how & 0x20) cut(2 - 2 * x, 2 - 2 * y);
            break;
        }
        default: {  // 0, and POV-Ray's choice for any other
            auto sharp = [&](double a, double b) { value = max(value, min(a, b)); };
            if (how & 0x10) sharp(1 - 2 * x, 2 * y - 1);
            if (how & 0x20) sharp(2 * x - 1, 2 * y - 1);
            if (how & 0x40) sharp(2 * x - 1, 1 - 2 * y);
            if (how & 0x80) sharp(1 - 2 * x, 1 - 2 * y);
            break;
        }
    }
    // The outer corners where two edges meet without a corner bit.
    switch (pattern.pavementExterior) {
        case 2: {
            const double a = 2 * x - 1;
            const double b = 2 * y - 1;
            if ((((how & 0x06) == 0x06) && (a >= 0.0) && (b <= 0.0)) ||
                (((how & 0x0C) == 0x0C) && (a <= 0.0) && (b <= 0.0)) ||
                (((how & 0x09) == 0x09) && (a <= 0.0) && (b >= 0.0)) ||
                (((how & 0x03) == 0x03) && (a >= 0.0) && (b >= 0.0)))
                value = max(value, min(sqrt(a * a + b * b), 1.0));
            break;
        }
        case 1: {
            auto cut = [&](double a, double b) { value = max(value, min(2.0 - (a + b), 1.0)); };
            if ((how & 0x06) == 0x06) cut(2 - 2 * x, 2 * y);
            if ((how & 0x0C) == 0x0C) cut(2 * x, 2 * y);
            if ((how & 0x09) == 0x09) cut(2 * x, 2 - 2 * y);
            if ((how & 0x03) == 0x03) cut(2 - 2 * x, 2 - 2 * y);
            break;
        }
        default:
            break;
    }
    return value;
}

}  // namespace

double PavementValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    // The parser keeps the numbers within the tables (lang's CheckPatternParameters); a
    // description made otherwise gets 0 rather than a read past them.
    const int sides = pattern.pavementSides;
    const int tiles = pattern.pavementTiles;
    const int maxTiles = sides == 6 ? 5 : 6;
    if (tiles < 1 || tiles > maxTiles) return 0.0;
    const int shapes = sides == 6   ? scene::kPavementHexagonShapes[tiles - 1]
                       : sides == 4 ? scene::kPavementSquareShapes[tiles - 1]
                                    : scene::kPavementTriangleShapes[tiles - 1];
    if (pattern.pavementNumber < 1 || pattern.pavementNumber > shapes) return 0.0;
    // POV-Ray's three exteriors, interiors and forms (four forms for squares), cyclically.
    const Paving resolved{tiles, pattern.pavementNumber, pattern.pavementExterior % 3,
                          pattern.pavementInterior % 3,
                          pattern.pavementForm % (sides == 4 ? 4 : 3)};
    switch (sides) {
        case 6:
            return HexagonPavement(p.x, p.z, resolved);
        case 4:
            return SquarePavement(p.x, p.z, resolved);
        default:
            return TrianglePavement(p.x, p.z, resolved);
    }
}

}  // namespace nsc::texture::patterns
