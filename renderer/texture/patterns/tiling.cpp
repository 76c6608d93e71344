// tiling N: POV-Ray 3.7's 27 tilings of the x-z plane (J. Grimbert's), numbered as POV-Ray
// numbers them. Each folds the point into one cell of the tiling's period and its mirror
// symmetries, then measures how far it is from its tile's edge: with one kind of tile, 0 is
// the tile's middle and 1 its edge; with k kinds, tile kind i takes the band [i/k, (i+1)/k]
// (POV-Ray's layout, reproduced to the bit: the folds and the distances are written in the
// same operations as POV-Ray's, since a different rounding moves the tile edges). The
// Penrose tilings, 25 to 27, are in tiling_penrose.cpp.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "renderer/texture/patterns/tiling_geometry.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

using namespace tiling;
using std::fabs;
using std::floor;
using std::max;
using std::min;

// The distance-to-edge measure of a unit square centred at 0.5: 0 in the middle, 1 on its edge.
double SquareCentre(double v) {
    return 2 * fabs(v - 0.5);
}

// The cell of a period's table at `index` (the unit cell's x plus its z times the row length,
// as POV-Ray's switch reads it); a point that rounds onto the period's far edge has an index
// past the table, where POV-Ray's switch takes no case: `none`.
template <typename Cell, std::size_t N>
const Cell& CellAt(const Cell (&table)[N], int index, const Cell& none) {
    return index >= 0 && index < static_cast<int>(N) ? table[index] : none;
}

// A domino's long side: its half-length measured past 0.5 (0 over the middle unit square).
double DominoLength(double v) {
    return 2 * (max(fabs(v), 0.5) - 0.5);
}

// 1: unit squares.
double Squares(double px, double pz) {
    double x = fabs(px);
    x -= floor(x);
    double z = fabs(pz);
    z -= floor(z);
    return max(SquareCentre(x), SquareCentre(z));
}

// 2: hexagons of unit side in a 3 x sqrt(3) period, folded to one twelfth of a hexagon.
double Hexagons(double px, double pz) {
    double x = px + 0.5;
    x -= 3.0 * floor(x / 3.0);
    double z = pz - kSqrt3 * floor(pz / kSqrt3);
    if (z > kSqrt3Half) z = kSqrt3 - z;
    if (x > 1.5) {
        x -= 1.5;
        z = kSqrt3Half - z;
    }
    if ((kSqrt3 * x + z) < kSqrt3Half) {  // the corner belongs to the next hexagon
        x = 0.5 - x;
        z = kSqrt3Half - z;
    }
    if (x > 1.0) x = 2.0 - x;
    const double across = 1.0 - (z / kSqrt3Half);
    const double slanted = 1.0 - (((kSqrt3 * x + z - kSqrt3Half)) / kSqrt3);
    return max(0.0, min(1.0, max(across, slanted)));
}

// The equilateral triangle of unit side folded from the unit x sqrt(3) cell: (x, z) ends in
// the left half of an upright triangle; `flip` counts the folds that turn one over.
void FoldTriangle(double& x, double& z, int& flip, bool flipAtApex) {
    if (z > kSqrt3Half) {
        z = kSqrt3 - z;
        flip = 1 - flip;
    }
    if (x > 0.5) x = 1.0 - x;
    if (x != 0.0) {
        if (z / x > kSqrt3) {
            z = kSqrt3Half - z;
            x = 0.5 - x;
            flip = 1 - flip;
        }
    } else {
        z = kSqrt3Half - z;
        x = 0.5;
        if (flipAtApex) flip = 1 - flip;
    }
}

// 3: equilateral triangles, upright ones in [0, 1/2], the others in [1/2, 1].
double Triangles(double px, double pz) {
    double x = px - floor(px);
    double z = pz - kSqrt3 * floor(pz / kSqrt3);
    int flip = 0;
    FoldTriangle(x, z, flip, false);
    const double base = 1.0 - (z * 2 * kSqrt3);
    const double side = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
    return flip / 2.0 + (0.5) * max(base, side);
}

// The 60-degree rhombus the lozenge and rhombus tilings share, from (x, z) in
// [0, 1] x [0, sqrt(3)/2] (the lozenge's own fold).
double LozengeValue(double x, double z) {
    if ((2.0 * z) > kSqrt3Half) {
        z = kSqrt3Half - z;
        x = 1.5 - x;
    }
    if (x > 0.75) x -= 1.0;
    if (x != 0.0 && z / x > kSqrt3) {
        z = kSqrt3Half - z;
        x = 0.5 - x;
    }
    const double base = 1.0 - (z * 4.0 * kSqrt3 / 3.0);
    const double side = 1.0 - (fabs(kSqrt3 * x - z) * kSqrt3 * 2.0 / 3.0);
    return max(base, side);
}

// 4: 60-degree rhombi, all alike.
double Lozenges(double px, double pz) {
    double x = px - floor(px);
    double z = pz - kSqrt3 * floor(pz / kSqrt3);
    if (z > kSqrt3Half) {
        z -= kSqrt3Half;
        x += 0.5;
    }
    return LozengeValue(x, z);
}

// 5: rhombi in three orientations (a cube seen along its diagonal), a third of [0, 1] each.
double Rhombi(double px, double pz) {
    double x = px + 0.5;
    x -= 3.0 * floor(x / 3.0);
    double z = pz - kSqrt3 * floor(pz / kSqrt3);
    int orientation = 0;
    if (z > kSqrt3Half) {
        z = kSqrt3 - z;
        orientation = 2 - orientation;
    }
    if (x > 1.5) {
        x -= 1.5;
        z = kSqrt3Half - z;
        orientation = 2 - orientation;
    }
    if (x < 0.5) {
        x = 1.0 - x;
        orientation = 2 - orientation;
    }
    x -= 0.5;
    // The upright rhombus is turned onto the one on its right.
    if (x == 0.0 || z / x > kSqrt3) {
        const double turnedX = (x / 2.0) + (z * kSqrt3Half);
        const double turnedZ = (z / 2.0) - (x * kSqrt3Half);
        z = turnedZ;
        x = turnedX;
        orientation = 1;
    }
    double value = LozengeValue(x, z);
    value /= 3.0;
    value += orientation / 3.0;
    return max(0.0, min(1.0, value));
}

// The 1 x 2 rectangles of tilings 6 and 18: `lying` ones along x take [1/2, 1] (with a
// half-unit band on each short end), standing ones [0, 1/2].
double Domino(double x, double z, bool lying) {
    if (lying) {
        x = SquareCentre(x);
        z = DominoLength(z);
    } else {
        x = DominoLength(x);
        z = SquareCentre(z);
    }
    return max(x, z);
}

// 6: 1 x 2 rectangles, a 4 x 4 period.
double Rectangles(double px, double pz) {
    double x = px - 4.0 * floor(px / 4.0);
    double z = pz - 4.0 * floor(pz / 4.0);
    // Each unit cell: the offset to its domino's centre and whether the domino lies along x.
    struct Cell {
        double dx, dz;
        bool lying;
    };
    static constexpr Cell kCells[16] = {
        {0, 1, true},  {2, 0, false}, {2, 0, false}, {3, 0, true},   // z in [0, 1)
        {0, 1, true},  {1, 2, true},  {3, 1, false}, {3, 1, false},  // [1, 2)
        {0, 2, false}, {1, 2, true},  {2, 3, true},  {4, 2, false},  // [2, 3)
        {1, 3, false}, {1, 3, false}, {2, 3, true},  {3, 4, true},   // [3, 4)
    };
    static constexpr Cell kNone = {0, 0, true};
    const Cell& c = CellAt(kCells, static_cast<int>(x) + static_cast<int>(z) * 4, kNone);
    x -= c.dx;
    z -= c.dz;
    const double delta = c.lying ? 1.0 : 0.0;
    return fabs(Domino(x, z, c.lying) / 2.0 + delta / 2);
}

// 7: octagons and squares (4.8.8).
double OctagonsSquares(double px, double pz) {
    double z = pz - (kSqrt2 + 1.0) * floor(pz / (kSqrt2 + 1.0));
    z -= kSqrt2Half + 0.5;
    z = fabs(z);
    double x = px - (kSqrt2 + 1.0) * floor(px / (kSqrt2 + 1.0));
    x -= kSqrt2Half + 0.5;
    x = fabs(x);
    if (z > x) std::swap(x, z);
    if ((x + z) < kSqrt2Half) return ((x + z) / kSqrt2);  // the square
    const double straight = 1.0 - z;
    const double diagonal = (kSqrt2 + kSqrt2Half - (x + z)) / kSqrt2;
    return max(0.500000000001, max(straight, diagonal));
}

// 8: rows of squares between rows of triangles (3.3.3.4.4); triangles take [0, 2/3], the
// squares [2/3, 1].
double SquaresTriangles(double px, double pz) {
    double x = px - floor(px);
    double z = pz - (2.0 + kSqrt3) * floor(pz / (kSqrt3 + 2.0));
    if (z > kSqrt3Half + 1.0) {
        z -= kSqrt3Half + 1.0;
        x += (x > 0.5) ? -0.5 : 0.5;
    }
    if (x > 0.5) x = 1.0 - x;
    z -= 1.0;
    if (z > 0.0) {
        int flip = 0;
        if (x != 0.0) {
            if (z / x > kSqrt3) {
                z = kSqrt3Half - z;
                x = 0.5 - x;
                flip = 1 - flip;
            }
        } else {
            z = kSqrt3Half - z;
            x = 0.5;
            flip = 1 - flip;
        }
        const double base = 1.0 - (2 * z * kSqrt3);
        const double side = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
        return (flip + max(base, side)) / 3.0;
    }
    if (z < -0.5) z = -1.0 - z;
    if (x > 0.5) x = 1.0 - x;
    const double alongX = min(2 + 2 * kSqrt3 * fabs(x), 3.0);
    const double alongZ = min(2 + 2 * kSqrt3 * fabs(z), 3.0);
    return (5.0000001 - min(alongX, alongZ)) / 3.0;
}

// The hexagon of unit side the trihexagonal tilings draw at the top right of their folded
// cell, in [2/3, 1].
double TrihexHexagon(double x, double z) {
    const double across = 2 + 2 * (z * kSqrt3);
    const double slanted = 2 + 2 * ((kSqrt3 * x + z - kSqrt3Half)) * kSqrt3Half;
    return max(5.0 - min(across, slanted), 2.0000001) / 3.0;
}

// 9: hexagons and triangles (3.6.3.6); the two triangle orientations take [0, 1/3] and
// [1/3, 2/3].
double HexagonsTriangles(double px, double pz) {
    double x = px + 0.5;
    x -= 2.0 * floor(x / 2.0);
    double z = pz - 2.0 * kSqrt3 * floor(pz / (kSqrt3 * 2.0));
    int flip = 0;
    if (z > kSqrt3) {
        z -= kSqrt3;
        x += (x < 1.0) ? 1.0 : -1.0;
    }
    if (z > kSqrt3Half) {
        z = kSqrt3 - z;
        flip = 1 - flip;
    }
    if (x > 1.0) x = 2.0 - x;
    if ((kSqrt3 * x + z) < kSqrt3Half) {
        const double base = 1.0 - (z * 2 * kSqrt3);
        const double side = 1.0 + ((kSqrt3 * x + z) - kSqrt3Half) * kSqrt3;
        return (flip + max(base, side)) / 3.0;
    }
    return TrihexHexagon(x, z);
}

// 10: unit squares, alternate rows offset by half a square.
double SquaresOffset(double px, double pz) {
    double z = pz - 2.0 * floor(pz / 2.0);
    double x = px;
    if (z > 1.0) {
        x += 0.5;
        z -= 1.0;
    }
    x -= floor(x);
    return max(SquareCentre(x), SquareCentre(z));
}

// A 3 x 3 block of four 1 x 2 rectangles turning around a unit square (tilings 11 and 12):
// the square takes [0, 1/3], the standing rectangles [1/3, 2/3], the lying ones [2/3, 1].
double PinwheelBlock(double x, double z) {
    struct Cell {
        double dx, dz;
        int kind;  // 0 the square, 1 standing, 2 lying
    };
    static constexpr Cell kCells[9] = {
        {0, 1, 2}, {2, 0, 1}, {2, 0, 1},  // z in [0, 1)
        {0, 1, 2}, {1, 1, 0}, {2, 2, 2},  // [1, 2)
        {1, 2, 1}, {1, 2, 1}, {2, 2, 2},  // [2, 3)
    };
    static constexpr Cell kNone = {0, 0, 2};
    const Cell& c = CellAt(kCells, static_cast<int>(x) + static_cast<int>(z) * 3, kNone);
    x -= c.dx;
    z -= c.dz;
    switch (c.kind) {
        case 1:
            x = fabs(x);
            x = 2.0 * (max(x, 0.5) - 0.5);
            z = 2.0 * fabs(z - 0.5);
            break;
        case 2:
            x = 2.0 * fabs(x - 0.5);
            z = fabs(z);
            z = 2.0 * (max(z, 0.5) - 0.5);
            break;
        default:
            x = 2.0 * fabs(x - 0.5);
            z = 2.0 * fabs(z - 0.5);
            break;
    }
    return ((max(x, z)) + c.kind) / 3.0;
}

// 11: the pinwheel block repeated.
double SquareRectangles(double px, double pz) {
    return PinwheelBlock(px - 3.0 * floor(px / 3.0), pz - 3.0 * floor(pz / 3.0));
}

// 12: the pinwheel block mirrored about x = 3 and z = 3, so that it turns both ways.
double RectanglesSquare(double px, double pz) {
    double x = px - 6.0 * floor(px / 6.0);
    x = fabs(x - 3.0);
    double z = pz - 6.0 * floor(pz / 6.0);
    z = fabs(z - 3.0);
    return PinwheelBlock(x, z);
}

// The folded cell of tilings 13 and 14: a square turned 45 degrees, scaled by sqrt(2) into a
// 4 x 4 period mirrored about its centre.
double InternalFold(double v, bool& low) {
    v *= kSqrt2;
    v -= 4.0 * floor(v / 4.0);
    v -= 2.0;
    low = v < 0;
    return fabs(v);
}

// 13: squares with an inner square, its four surrounding pieces in two kinds.
double SquaresInternal(double px, double pz) {
    bool lowX = false, lowZ = false;
    double x = InternalFold(px, lowX);
    double z = InternalFold(pz, lowZ);
    switch (static_cast<int>(x) + static_cast<int>(z) * 2) {
        case 0: {
            x = max(x - 0.5, 0.0) * 2.0;
            z = max(z - 0.5, 0.0) * 2.0;
            return max(x, z) / 3.0;
        }
        case 1: {
            double value = (2.0 + fabs(1.5 - x) * 2.0) / 3.0;
            if (z > 0.5) value = max(value, (3.0 - kSqrt2 * fabs(x - z)) / 3.0);
            return value;
        }
        case 2: {
            double value = (1.0 + fabs(1.5 - z) * 2.0) / 3.0;
            if (x > 0.5) value = max(value, (2.0 - kSqrt2 * fabs(x - z)) / 3.0);
            return value;
        }
        case 3:
            if (x > z)
                return max((2.0 + fabs(1.5 - x) * 2.0) / 3.0, (3.0 - kSqrt2 * fabs(z - x)) / 3.0);
            return max((1.0 + fabs(1.5 - z) * 2.0) / 3.0, (2.0 - kSqrt2 * fabs(x - z)) / 3.0);
    }
    return 0.0;
}

// 14: tiling 13 with each of the four surrounding pieces its own kind (five bands).
double SquaresInternal5(double px, double pz) {
    bool lowX = false, lowZ = false;
    double x = InternalFold(px, lowX);
    double z = InternalFold(pz, lowZ);
    const int kindX = lowX ? 1 : 0;
    const int kindZ = lowZ ? 2 : 3;
    switch (static_cast<int>(x) + static_cast<int>(z) * 2) {
        case 0:
            x = max(x - 0.5, 0.0) * 2.0;
            z = max(z - 0.5, 0.0) * 2.0;
            return (4.000001 + max(x, z)) / 5.0;
        case 1: {
            double value = fabs(1.5 - x) * 2.0;
            if (z > 0.5) value = max(value, 1.0 - kSqrt2 * fabs(x - z));
            return (value + kindX) / 5.0;
        }
        case 2: {
            double value = fabs(1.5 - z) * 2.0;
            if (x > 0.5) value = max(value, 1.0 - kSqrt2 * fabs(x - z));
            return (value + kindZ) / 5.0;
        }
        case 3:
            if (x > z) return (max(fabs(1.5 - x) * 2.0, 1.0 - kSqrt2 * fabs(z - x)) + kindX) / 5.0;
            return (max(fabs(1.5 - z) * 2.0, 1.0 - kSqrt2 * fabs(x - z)) + kindZ) / 5.0;
    }
    return 0.0;
}

// 15: unit squares and 2 x 2 squares, a 5 x 5 period; the small ones take [0, 1/2].
double SquaresDouble(double px, double pz) {
    double x = px - 5.0 * floor(px / 5.0);
    double z = pz - 5.0 * floor(pz / 5.0);
    // Each unit cell: the offset to its square's centre (a small square's lower corner), and
    // whether it is part of a large one.
    struct Cell {
        double dx, dz;
        bool large;
    };
    static constexpr Cell kCells[25] = {
        {0, 0, false}, {2, 0, true},  {2, 0, true},  {4, 1, true},  {4, 1, true},   // z [0, 1)
        {1, 2, true},  {1, 2, true},  {2, 1, false}, {4, 1, true},  {4, 1, true},   // [1, 2)
        {1, 2, true},  {1, 2, true},  {3, 3, true},  {3, 3, true},  {4, 2, false},  // [2, 3)
        {0, 4, true},  {1, 3, false}, {3, 3, true},  {3, 3, true},  {5, 4, true},   // [3, 4)
        {0, 4, true},  {2, 5, true},  {2, 5, true},  {3, 4, false}, {5, 4, true},   // [4, 5)
    };
    static constexpr Cell kNone = {0, 0, true};
    const Cell& c = CellAt(kCells, static_cast<int>(x) + static_cast<int>(z) * 5, kNone);
    x -= c.dx;
    z -= c.dz;
    const double delta = c.large ? 0.50000001 : 0.0;
    if (c.large) {
        x = DominoLength(x);
        z = DominoLength(z);
    } else {
        x = SquareCentre(x);
        z = SquareCentre(z);
    }
    return fabs((max(x, z)) / 2.0 + delta);
}

// The folded cell of tilings 16 and 17 (3.4.6.4: hexagons, squares and triangles): the
// (3 + sqrt(3)) x 2(1 + sqrt(3)) period folded to [0, 1 + sqrt(3)/2]^2; `turned` says that the
// lower part was turned onto the upper one, `mirrorX` and `mirrorZ` count the mirrors.
struct HexSquareFold {
    double x, z;
    int turned = 0, mirrorX = 0, mirrorZ = 0;
};

HexSquareFold FoldHexSquare(double px, double pz) {
    HexSquareFold f;
    double x = px + 0.5;
    x -= (3.0 + kSqrt3) * floor(x / (3.0 + kSqrt3));
    double z = pz - 2.0 * (1.0 + kSqrt3) * floor(pz / ((kSqrt3 + 1.0) * 2.0));
    if (x > (kSqrt3Half + 1.5)) {
        x -= (kSqrt3Half + 1.5);
        z += (z < kSqrt3 + 1.0) ? (kSqrt3Half + 0.5) : (-1 * (kSqrt3Half + 0.5));
    }
    if (z > (kSqrt3 + 1.0)) z -= kSqrt3 + 1.0;
    if (z > (0.5 + kSqrt3Half)) {
        z = kSqrt3 + 1.0 - z;
        f.mirrorZ = 1 - f.mirrorZ;
    }
    if (x > (1.0 + kSqrt3Half)) {
        x = kSqrt3 + 2.0 - x;
        f.mirrorX = 1 - f.mirrorX;
    }
    if (((kSqrt3 * x + z) < (kSqrt3Half + 2.0)) && (x < 0.5 + kSqrt3Half)) {
        // A triangle or a square: turned by 60 degrees about the hexagon's corner.
        z -= 0.5 + kSqrt3Half;
        x -= 1.0 + kSqrt3Half;
        const double turnedX = (x / 2.0) - (z * kSqrt3Half);
        const double turnedZ = (z / 2.0) + (x * kSqrt3Half);
        z = turnedZ;
        x = turnedX;
        z += 0.5 + kSqrt3Half;
        x += 1.0 + kSqrt3Half;
        f.turned = 1 - f.turned;
        if (z < 0) z *= -1;
        if (x > (1.0 + kSqrt3Half)) {
            x = kSqrt3 + 2.0 - x;
            f.mirrorX = 1 - f.mirrorX;
            f.mirrorZ = 1 - f.mirrorZ;
        }
    }
    f.x = x;
    f.z = z;
    return f;
}

bool InHexagon(const HexSquareFold& f) {
    return !((kSqrt3 * f.x + f.z) < (kSqrt3Half + 2.0)) && !(f.z < 0.5);
}

// The hexagon's distance to its edge, 0 on the edge (3 at its centre).
double HexSquareHexagonDistance(double x, double z) {
    z = fabs(z - 0.5);
    x = fabs(x - kSqrt3Half);
    return min(2 * z * kSqrt3, ((kSqrt3 * x + z)) * kSqrt3 - 1.5);
}

// 16: the hexagon takes [2/3, 1], the squares [1/3, 2/3], the triangles [0, 1/3].
double HexagonsSquaresTriangles(double px, double pz) {
    const HexSquareFold f = FoldHexSquare(px, pz);
    if (InHexagon(f)) {
        double value = 3.0 - HexSquareHexagonDistance(f.x, f.z);
        value = max(value, 2.0000001);
        return value / 3.0;
    }
    if (!(f.z < 0.5)) return 0.0;
    if (f.x > kSqrt3Half + 0.5) {
        const double x = f.x - (kSqrt3Half + 0.5);
        const double z = f.z - 0.5;
        const double a = max(1.0 + z * 2 * kSqrt3, 0.0);
        const double b = max(1.0 - x * 2 * kSqrt3, 0.0);
        return max(a, b) / 3.0;
    }
    const double x = fabs(f.x - (kSqrt3Half + 0.5));
    const double side = ((kSqrt3 * f.z + x)) * kSqrt3 + 0.5;
    const double base = 2.0 - (x * 2.0 * kSqrt3);
    return (max(base, side)) / 3.0;
}

// 17: as 16, with the tiles in six bands by their orientation: the three square directions,
// the two triangle orientations, the hexagon.
double HexagonsSquaresTriangles6(double px, double pz) {
    const HexSquareFold f = FoldHexSquare(px, pz);
    if (InHexagon(f)) {
        double value = 6.0 - HexSquareHexagonDistance(f.x, f.z);
        value = max(value, 5.000001);
        return value / 6.0;
    }
    if (!(f.z < 0.5)) return 0.0;
    if (f.x > kSqrt3Half + 0.5) {
        const double x = f.x - (kSqrt3Half + 0.5);
        const double z = f.z - 0.5;
        const double a = max(1.0 + z * 2 * kSqrt3, 0.0);
        const double b = max(1.0 - x * 2 * kSqrt3, 0.0);
        return (max(a, b) + f.turned * (1.000001 + ((f.mirrorX + f.mirrorZ) % 2))) / 6.0;
    }
    const double x = fabs(f.x - (kSqrt3Half + 0.5));
    const double side = ((kSqrt3 * f.z + x)) * kSqrt3 + 0.5;
    const double base = 2.0 - (x * 2.0 * kSqrt3);
    double value = max(base, side);
    value = ((f.turned + f.mirrorX) % 2) ? 2.0 + value : 3.0 + value;
    return value / 6.0;
}

// 18: pairs of 1 x 2 rectangles, a 4 x 4 period (a basket weave).
double RectanglePairs(double px, double pz) {
    double x = px - 4.0 * floor(px / 4.0);
    double z = pz - 4.0 * floor(pz / 4.0);
    struct Cell {
        double dx, dz;
        bool lying;
    };
    static constexpr Cell kCells[16] = {
        {0, 1, true},  {1, 1, true},  {3, 0, false}, {3, 0, false},  // z in [0, 1)
        {0, 1, true},  {1, 1, true},  {3, 1, false}, {3, 1, false},  // [1, 2)
        {1, 2, false}, {1, 2, false}, {2, 3, true},  {3, 3, true},   // [2, 3)
        {1, 3, false}, {1, 3, false}, {2, 3, true},  {3, 3, true},   // [3, 4)
    };
    static constexpr Cell kNone = {0, 0, true};
    const Cell& c = CellAt(kCells, static_cast<int>(x) + static_cast<int>(z) * 4, kNone);
    x -= c.dx;
    z -= c.dz;
    const double delta = c.lying ? 1.0 : 0.0;
    return fabs((Domino(x, z, c.lying) + delta) / 2.0);
}

// Tilings 19 and 20 (3.3.3.3.6, the snub hexagonal tiling and its mirror image), after the
// handed shift of the rows: hexagons in [2/3, 1], triangles by orientation in [0, 2/3].
double SnubHexagonal(double x, double z) {
    int flip = 0;
    int row = static_cast<int>(z / kSqrt3Half);
    if (row == 2) {
        row = 1;
        z = 2 * kSqrt3 - z;
        flip = 1 - flip;
    }
    if ((!row) || (x > 2.0) || ((z + kSqrt3 * x < kSqrt3) || (kSqrt3 * x - z > kSqrt3))) {
        x -= 1.0 * floor(x / 1.0);
        z -= kSqrt3 * floor(z / kSqrt3);
        FoldTriangle(x, z, flip, true);
        const double base = 1.0 - (z * 2 * kSqrt3);
        const double side = 1.0 - ((kSqrt3 * x - z) * kSqrt3);
        return (flip + max(base, side)) / 3.0;
    }
    z -= kSqrt3Half;
    if (x > 1.0) x = 2.0 - x;
    const double across = 2 + 2 * (z * kSqrt3);
    const double slanted = 2 + 2 * ((kSqrt3 * x + z - kSqrt3Half)) * kSqrt3Half;
    return max(5.0 - min(across, slanted), 2.000001) / 3.0;
}

// The rows of the snub hexagonal tilings: each band of three triangle heights is shifted by
// half a unit along x, to the right (19) or the left (20).
int SnubBand(double z) {
    int band = static_cast<int>(z / kSqrt3Half);
    band /= 3;
    if (z < 0) band -= 1;
    return band;
}

// 19: right-handed.
double SnubHexagonalRight(double px, double pz) {
    double x = px + SnubBand(pz) / 2.0;
    double z = pz - 3 * kSqrt3Half * floor(pz / (3 * kSqrt3Half));
    x += 7.0;
    x -= 7.0 * floor(x / 7.0);
    if ((x > 4.5) && (z > kSqrt3)) {
        x -= 4.5;
        z -= kSqrt3Half;
    }
    if ((x > 5.0) && (z < kSqrt3Half)) {
        x -= 5;
        z += kSqrt3;
    }
    if ((x > 2.5) && (z < kSqrt3)) {
        x -= 2.5;
        z += kSqrt3Half;
    }
    return SnubHexagonal(x, z);
}

// 20: left-handed.
double SnubHexagonalLeft(double px, double pz) {
    double x = px - SnubBand(pz) / 2.0;
    double z = pz - 3 * kSqrt3Half * floor(pz / (3 * kSqrt3Half));
    x += 7.0;
    x -= 7.0 * floor(x / 7.0);
    if ((x > 2.0) && (z < kSqrt3Half)) {
        x -= 2.0;
        z += kSqrt3;
    }
    if ((x > 4.5) && (z < kSqrt3)) {
        x -= 4.5;
        z += kSqrt3Half;
    }
    if ((x > 2.5) && (z > kSqrt3)) {
        x -= 2.5;
        z -= kSqrt3Half;
    }
    return SnubHexagonal(x, z);
}

// 21: squares and triangles (3.3.4.3.4, the snub square tiling); the triangles in four
// orientations take [0, 2/3], the squares in two [2/3, 1].
double SnubSquare(double px, double pz) {
    constexpr double kHalf = kSqrt3Half + 0.5;
    double x = px - (1.0 + kSqrt3) * floor(px / (1.0 + kSqrt3));
    double z = pz - (1.0 + kSqrt3) * floor(pz / (1.0 + kSqrt3));
    int square = 0;  // which of the two square orientations
    int side = 0;    // mirrored in x
    if (z > 0.5 + kSqrt3Half) {
        z = 1.0 + kSqrt3 - z;
        square = 1 - square;
    }
    if (x > 0.5 + kSqrt3Half) {
        x = 1.0 + kSqrt3 - x;
        square = 1 - square;
        side = 1;
    }
    const int flopX = (2.0 * x + (kSqrt3 - 1.0) * 2.0 * z / (kSqrt3 + 1.0) > (kSqrt3)) ? 1 : 0;
    const int flopZ =
        (2.0 * z * kSqrt3 + (kSqrt3 - 3.0) * 2.0 * x / (kSqrt3 + 1.0) > (kSqrt3)) ? 1 : 0;
    int triangle = 0;  // which of the four triangle orientations
    switch (flopX + 2 * flopZ) {
        case 0:
            triangle = 2 * side;
            break;
        case 1: {  // turned clockwise
            triangle = side ? 1 + 2 * square : 3 - 2 * square;
            const double t = x;
            x = z;
            z = kHalf - t;
            break;
        }
        case 2: {  // turned counter-clockwise
            triangle = side ? 3 - 2 * square : 1 + 2 * square;
            const double t = z;
            z = x;
            x = kSqrt3Half + 0.5 - t;
            break;
        }
        case 3:  // point symmetry
            triangle = side ? 0 : 2;
            x = kSqrt3Half + 0.5 - x;
            z = kSqrt3Half + 0.5 - z;
            break;
    }
    if (x == 0.0) {
        z = 0.0;
        x = 0.0;
    }
    double slope = (z * 2 * kSqrt3) - kSqrt3 + x * 2;
    if (slope < 0) {
        const double a = -1.5 / kSqrt3 * slope;
        const double b = 2.0 * x * kSqrt3;
        return (triangle + 1.0 - min(a, b)) / 6.0;
    }
    slope *= 1.5 / kSqrt3;
    slope = min(slope, 1.0);
    if (square) {
        slope *= -1;
        slope += 6.0;
        slope /= 6.0;
        slope = max(slope, 5.000001 / 6.0);
        return min(slope, 1.0);
    }
    slope *= -1;
    slope += 5.0;
    slope /= 6.0;
    slope = min(slope, 5.0 / 6.0);
    return max(slope, 4.000001 / 6.0);
}

// 22: dodecagons and triangles (3.12.12); the triangles in two orientations take [0, 2/3],
// the dodecagons [2/3, 1].
double DodecagonsTriangles(double px, double pz) {
    double x = px - (2.0 + kSqrt3) * floor(px / (2.0 + kSqrt3));
    double z = pz - (3.0 + 2.0 * kSqrt3) * floor(pz / (3.0 + 2.0 * kSqrt3));
    int flip = 0;
    if (z > kSqrt3 + 1.5) {
        z -= kSqrt3 + 1.5;
        x += (x < (1.0 + kSqrt3Half) ? 1.0 : -1.0) * (1.0 + kSqrt3Half);
    }
    if (x > 1.0 + kSqrt3Half) x = 2.0 + kSqrt3 - x;
    if (z > 1.0 + kSqrt3Half) {
        z = 2.0 + kSqrt3 - z;
        flip = 1 - flip;
    }
    double d2 = x - kSqrt3Half - 0.5 + z * kSqrt3;
    if (d2 < 0.0) {
        const double tx = x, tz = z;
        x = (1.0 + kSqrt3) / 4.0 + 0.5 * tx - kSqrt3Half * tz;
        z = (3.0 + kSqrt3) / 4.0 - kSqrt3Half * tx - 0.5 * tz;
        d2 *= -1.0;
    }
    const double d1 = (z * 3.0);
    double d3 = z - kSqrt3Half - 0.5 + x * kSqrt3;
    d3 *= kSqrt3;
    d2 *= kSqrt3;
    const double d4 = (x * 3.0);
    if (d3 < 0.0) return (max(d3, -1.0) + (1 + flip)) / 3.0;
    double value = min(min(min(min(d1, d2), d3), d4), 1.0);
    return (3.0000001 - value) / 3.0;
}

// The folded cell of tilings 23 and 24 (4.6.12: dodecagons, hexagons and squares).
struct DodecaHexFold {
    double x, z;
    int mirrorX = 0, mirrorZ = 0;
};

DodecaHexFold FoldDodecaHex(double px, double pz) {
    DodecaHexFold f;
    double x = px - (3.0 + kSqrt3) * floor(px / (3.0 + kSqrt3));
    double z = pz - (3.0 + 3.0 * kSqrt3) * floor(pz / (3.0 + 3.0 * kSqrt3));
    if (z > 1.5 * kSqrt3 + 1.5) {
        z -= 1.5 * kSqrt3 + 1.5;
        x += (x < (1.5 + kSqrt3Half) ? 1.0 : -1.0) * (1.5 + kSqrt3Half);
    }
    if (x > 1.5 + kSqrt3Half) {
        x = 3.0 + kSqrt3 - x;
        f.mirrorX = 1 - f.mirrorX;
    }
    if (z > 1.0 + kSqrt3) {
        z = 2.0 + 2.0 * kSqrt3 - z;
        f.mirrorZ = 1 - f.mirrorZ;
    }
    if (x - kSqrt3Half - 1.5 + z * kSqrt3 < 0.0) {
        const double tx = x, tz = z;
        x = (3.0 + kSqrt3) / 4.0 + 0.5 * tx - kSqrt3Half * tz;
        z = (3.0 + 3.0 * kSqrt3) / 4.0 - kSqrt3Half * tx - 0.5 * tz;
    }
    f.x = x;
    f.z = z;
    return f;
}

// The value in the folded 4.6.12 cell before its division by the number of bands: the
// dodecagon's band starts at `dodecagonBase`, the slanted square's at `squareBase`.
double DodecaHexValue(const DodecaHexFold& f, double dodecagonBase, double squareBase) {
    const double x = f.x, z = f.z;
    double d2 = x - kSqrt3Half - 2.5 + z * kSqrt3;
    double d1 = (z * 2.0) - kSqrt3;
    double d3 = z - 1.5 * kSqrt3 - 0.5 + x * kSqrt3;
    double d4 = ((x - 0.5) * 2.0);
    if ((d2 >= 0.0) && (d1 >= 0.0) && (d3 >= 0.0) && (d4 >= 0.0)) {
        const double value = min(min(min(min(d1, d2), d3), d4), 1.0);
        return dodecagonBase - value;
    }
    double d5 = 2 * z - 2 * kSqrt3 - 1.0;
    if (d5 >= 0) {  // the upright square
        d4 *= -1.0;
        return 2.0 - min(d5, d4);
    }
    double d6 = kSqrt3 * x - z - kSqrt3Half + 0.5;
    double d7 = d6 - 2.0;
    switch ((d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0)) {
        case 1:  // the hexagon on the left
            d5 *= -1.0;
            d6 *= -1.0;
            d3 *= -1.0;
            return 1.0 - min(min(min(d6, d3), d5), 1.0);
        case 2:  // the hexagon below
            d1 *= -1.0;
            return 1.0 - min(min(d7, d1), 1.0);
        default:  // the slanted square
            d2 *= -1.0;
            d7 *= -1.0;
            return squareBase - min(min(d6, d2), d7);
    }
}

// 23: hexagons [0, 1/3], squares [1/3, 2/3], dodecagons [2/3, 1].
double DodecagonsHexagons(double px, double pz) {
    const DodecaHexFold f = FoldDodecaHex(px, pz);
    return DodecaHexValue(f, 3.000001, 2.0) / 3.0;
}

// 24: as 23 in five bands: the hexagons, the upright squares, the two slanted square
// orientations, the dodecagons.
double DodecagonsHexagons5(double px, double pz) {
    const DodecaHexFold f = FoldDodecaHex(px, pz);
    return DodecaHexValue(f, 5.000001, (f.mirrorZ + f.mirrorX) % 2 + 3.0) / 5.0;
}

using TilingFunction = double (*)(double x, double z);

// POV-Ray's tiling numbers 1 to 24, in order.
constexpr TilingFunction kTilings[] = {
    Squares,
    Hexagons,
    Triangles,
    Lozenges,
    Rhombi,
    Rectangles,
    OctagonsSquares,
    SquaresTriangles,
    HexagonsTriangles,
    SquaresOffset,
    SquareRectangles,
    RectanglesSquare,
    SquaresInternal,
    SquaresInternal5,
    SquaresDouble,
    HexagonsSquaresTriangles,
    HexagonsSquaresTriangles6,
    RectanglePairs,
    SnubHexagonalRight,
    SnubHexagonalLeft,
    SnubSquare,
    DodecagonsTriangles,
    DodecagonsHexagons,
    DodecagonsHexagons5,
};

}  // namespace

double TilingValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    const int n = pattern.tilingType;
    switch (n) {
        case 25:
            return PenrosePentagonsValue(p.x, p.z);
        case 26:
            return PenroseValue(p.x, p.z, false);
        case 27:
            return PenroseValue(p.x, p.z, true);
        default:
            // The parser allows 1 to 27; POV-Ray draws any other number as squares.
            if (n < 1 || n > 24) return Squares(p.x, p.z);
            return kTilings[n - 1](p.x, p.z);
    }
}

}  // namespace nsc::texture::patterns
