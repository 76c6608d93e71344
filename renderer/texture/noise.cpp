// POV-Ray 3.7's noise, rebuilt from its description in docs/noise.md. Every sum and product is
// written in the order POV-Ray evaluates it (left to right, one rounding each: the library is
// compiled without FMA contraction), which is what makes the values agree to the last bit.
#include "renderer/texture/noise.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <utility>

namespace nsc::texture {

namespace {

// The generator POV-Ray fills its noise tables with: the 32-bit linear congruential step of its
// rand() (the language's rand() in lang/eval/builtins.cpp is the same one), of which it keeps
// bits 16 to 30.
class TableRandom {
  public:
    constexpr explicit TableRandom(std::uint32_t seed) : state_(seed) {}
    constexpr int Next15Bits() {
        state_ = state_ * 1812433253u + 12345u;
        return static_cast<int>((state_ >> 16) & 0x7FFFu);
    }

  private:
    std::uint32_t state_;
};

// A double to int as x86-64 converts it (cvttsd2si): truncation toward zero, and INT_MIN for
// NaN and anything outside int's range. C++ leaves those undefined; POV-Ray's build gets this
// instruction, so a point beyond 2^31 still has POV-Ray's (meaningless but definite) noise.
constexpr int TruncateToInt(double d) {
    if (!(d > -2147483649.0 && d < 2147483648.0)) return INT_MIN;
    return static_cast<int>(d);
}

double ClampToUnit(double v) {
    if (v < 0.0) v = 0.0;
    if (v > 1.0) v = 1.0;
    return v;
}

// Hermite smoothstep 3t^2 - 2t^3, as POV-Ray writes it: t * t * (3 - 2t).
double SCurve(double t) {
    return t * t * (3.0 - 2.0 * t);
}

// ---------------------------------------------------------------------------------------------
// The original lattice: generators 1 and 2, and the vector noise.
//
// Every integer lattice point carries a value and a gradient, four consecutive entries of
// kLatticeRandom starting at a hashed index 0..255; the noise blends the eight corners of the
// point's cell, each corner's linear function value + gradient . offset, weighted by SCurve.

constexpr int kLatticePeriod = 4096;  // the hash repeats every 4096 cells along each axis
constexpr int kLatticeMask = kLatticePeriod - 1;
// POV-Ray shifts the cell numbers by this before wrapping them (its MINX "scaling value");
// 10000 is not a multiple of 4096, so the shift changes which hash a cell gets.
constexpr std::int64_t kLatticeShift = 10000;
// Negative coordinates are floored as trunc(x - (1 - kLatticeEpsilon)), POV-Ray's EPSILON.
constexpr double kLatticeEpsilon = 1.0e-10;

// A permutation of 0..4095: POV-Ray shuffles the identity from the last entry down, swapping
// entry i with entry (TableRandom(0) % 4096).
constexpr std::array<std::uint16_t, kLatticePeriod> MakeLatticeHash() {
    std::array<std::uint16_t, kLatticePeriod> hash{};
    for (int i = 0; i < kLatticePeriod; ++i) hash[i] = static_cast<std::uint16_t>(i);
    TableRandom random(0);
    for (int i = kLatticePeriod - 1; i >= 0; --i) {
        const int j = random.Next15Bits() % kLatticePeriod;
        const std::uint16_t held = hash[i];
        hash[i] = hash[j];
        hash[j] = held;
    }
    return hash;
}
constexpr std::array<std::uint16_t, kLatticePeriod> kLatticeHash = MakeLatticeHash();

// The lattice's random values in [-1, 1]. Literal data, not generated: these are the 267
// numbers of POV-Ray 3.7's RTable (source/backend/texture/texture.cpp, POV-Ray 3.7, copyright
// Persistence of Vision Raytracer Pty. Ltd., AGPL-3.0), as POV-Ray's source writes them. Its
// code does not say where they came from, so there is no generator to run instead.
// clang-format off
constexpr std::array<double, 267> kLatticeRandom = {
             -1,    0.604974,   -0.937102,    0.414115,    0.576226,  -0.0161593,
       0.432334,    0.103685,    0.590539,   0.0286412,     0.46981,    -0.84622,
     -0.0734112,   -0.304097,    -0.40206,   -0.210132,   -0.919127,    0.652033,
       -0.83151,   -0.183948,   -0.671107,    0.852476,    0.043595,   -0.404532,
        0.75494,   -0.335653,    0.618433,    0.605707,    0.708583,   -0.477195,
       0.899474,    0.490623,    0.221729,   -0.400381,   -0.853727,   -0.932586,
       0.659113,    0.961303,    0.325948,   -0.750851,    0.842466,    0.734401,
      -0.649866,    0.394491,   -0.466056,   -0.434073,    0.109026,   0.0847028,
      -0.738857,    0.241505,     0.16228,    -0.71426,   -0.883665,   -0.150408,
       -0.90396,   -0.686549,   -0.785214,    0.488548,   0.0246433,    0.142473,
      -0.602136,    0.375845, -0.00779736,    0.498955,   -0.268147,    0.856382,
      -0.386007,   -0.596094,   -0.867735,   -0.570977,   -0.914366,     0.28896,
       0.672206,   -0.233783,     0.94815,    0.895262,    0.343252,   -0.173388,
      -0.767971,   -0.314748,    0.824308,   -0.342092,    0.721431,    -0.24004,
       -0.63653,    0.553277,    0.376272,    0.158984,   -0.452659,    0.396323,
      -0.420676,   -0.454154,    0.122179,    0.295857,   0.0664225,   -0.202075,
      -0.724788,    0.453513,    0.224567,   -0.908812,    0.176349,   -0.320516,
      -0.697139,    0.742702,   -0.900786,    0.471489,   -0.133532,    0.119127,
      -0.889769,    -0.23183,   -0.669673,   -0.046891,   -0.803433,   -0.966735,
       0.475578,   -0.652644,   0.0112459,   -0.730007,    0.128283,    0.145647,
      -0.619318,    0.272023,    0.392966,    0.646418,  -0.0207675,   -0.315908,
       0.480797,    0.535668,   -0.250172,    -0.83093,   -0.653773,   -0.443809,
       0.119982,   -0.897642,     0.89453,    0.165789,    0.633875,   -0.886839,
       0.930877,   -0.537194,    0.587732,    0.722011,   -0.209461,  -0.0424659,
      -0.814267,   -0.919432,    0.280262,    -0.66302,   -0.558099,   -0.537469,
      -0.598779,    0.929656,   -0.170794,   -0.537163,    0.312581,    0.959442,
       0.722652,    0.499931,    0.175616,   -0.534874,   -0.685115,    0.444999,
        0.17171,    0.108202,   -0.768704,   -0.463828,    0.254231,    0.546014,
       0.869474,    0.875212,   -0.944427,    0.130724,   -0.110185,    0.312184,
       -0.33138,   -0.629206,   0.0606546,    0.722866,  -0.0979477,    0.821561,
      0.0931258,   -0.972808,   0.0318151,   -0.867033,   -0.387228,    0.280995,
      -0.218189,   -0.539178,   -0.427359,   -0.602075,    0.311971,    0.277974,
       0.773159,    0.592493,  -0.0331884,   -0.630854,   -0.269947,    0.339132,
       0.581079,    0.209461,   -0.317433,   -0.284993,    0.181323,    0.341634,
       0.804959,   -0.229572,   -0.758907,   -0.336721,    0.605463,   -0.991272,
     -0.0188754,   -0.300191,    0.368307,   -0.176135,     -0.3832,   -0.749569,
        0.62356,   -0.573938,    0.278309,   -0.971313,    0.839994,   -0.830686,
       0.439078,     0.66128,    0.694514,   0.0565042,     0.54342,   -0.438804,
     -0.0228428,   -0.687068,    0.857267,    0.301991,   -0.494255,   -0.941039,
       0.775509,    0.410575,   -0.362081,   -0.671534,   -0.348379,    0.932433,
       0.886442,    0.868681,   -0.225666,   -0.062211,  -0.0976425,   -0.641444,
      -0.848112,    0.724697,    0.473503,    0.998749,    0.174701,    0.559625,
      -0.029099,   -0.337392,   -0.958129,   -0.659785,    0.236042,   -0.246937,
       0.659449,   -0.027512,    0.821897,   -0.226215,   0.0181735,    0.500481,
      -0.420127,   -0.427878,    0.566186,
};
// clang-format on

// Where a coordinate falls on the lattice: its cell (wrapped) and the offsets to the cell's
// low and high corners, with the blend weights of the high corner (rise) and low one (fall).
struct LatticeAxis {
    int cell;
    double fromLow, fromHigh;
    double rise, fall;
};

LatticeAxis PlaceOnLattice(double x) {
    // floor(x), except that a point less than 1e-10 below a negative integer (or below 0)
    // counts as in the cell above it, with a tiny negative offset: POV-Ray's rounding.
    const int low = x >= 0 ? TruncateToInt(x) : TruncateToInt(x - (1 - kLatticeEpsilon));
    LatticeAxis a;
    a.cell = static_cast<int>((static_cast<std::int64_t>(low) + kLatticeShift) & kLatticeMask);
    a.fromLow = x - low;
    a.fromHigh = a.fromLow - 1;
    a.rise = SCurve(a.fromLow);
    a.fall = 1 - a.rise;
    return a;
}

// The hash of the column of cells at (x, y); cell numbers may be one past the period.
int ColumnHash(int x, int y) {
    return kLatticeHash[(kLatticeHash[x & kLatticeMask] ^ y) & kLatticeMask];
}

// Where a lattice point's four numbers start in kLatticeRandom.
int LatticeEntry(int columnHash, int z) {
    return kLatticeHash[(columnHash ^ z) & kLatticeMask] & 0xFF;
}

// One corner's share: its weight times its linear function (value + gradient . offset) at the
// point; the value is half the first of its four numbers.
double CornerTerm(int entry, double weight, double dx, double dy, double dz) {
    const double* r = &kLatticeRandom[static_cast<std::size_t>(entry)];
    return weight * (0.5 * r[0] + r[1] * dx + r[2] * dy + r[3] * dz);
}

// A corner of a cell: 0 for the low side, 1 for the high side, along x, y and z.
struct Corner {
    int x, y, z;
};

// The orders in which POV-Ray adds up the corners (they fix the rounding of the sums): the
// scalar noise goes x fastest, then y, then z; the vector noise goes round the low square and
// back round the high one.
constexpr Corner kScalarNoiseCorners[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                           {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
constexpr Corner kVectorNoiseCorners[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                           {0, 1, 1}, {1, 1, 1}, {1, 0, 1}, {0, 0, 1}};

// The cell around a point, as both lattice noises read it.
class LatticeCell {
  public:
    explicit LatticeCell(const glm::dvec3& p)
        : axes_{PlaceOnLattice(p.x), PlaceOnLattice(p.y), PlaceOnLattice(p.z)} {
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                columnHash_[i][j] = ColumnHash(axes_[0].cell + i, axes_[1].cell + j);
    }

    // The corner's scalar term.
    double Term(Corner c) const {
        return CornerTerm(Entry(c), Weight(c), Offset(0, c.x), Offset(1, c.y), Offset(2, c.z));
    }

    // The corner's vector term: for x from its entry, for y and z from the entries 4 and 8 on.
    glm::dvec3 VectorTerm(Corner c) const {
        const int entry = Entry(c);
        const double weight = Weight(c);
        const double dx = Offset(0, c.x), dy = Offset(1, c.y), dz = Offset(2, c.z);
        return {CornerTerm(entry, weight, dx, dy, dz), CornerTerm(entry + 4, weight, dx, dy, dz),
                CornerTerm(entry + 8, weight, dx, dy, dz)};
    }

  private:
    int Entry(Corner c) const { return LatticeEntry(columnHash_[c.x][c.y], axes_[2].cell + c.z); }
    double Blend(int axis, int side) const { return side ? axes_[axis].rise : axes_[axis].fall; }
    // (x blend * y blend) * z blend, as POV-Ray groups it.
    double Weight(Corner c) const { return Blend(0, c.x) * Blend(1, c.y) * Blend(2, c.z); }
    double Offset(int axis, int side) const {
        return side ? axes_[axis].fromHigh : axes_[axis].fromLow;
    }

    LatticeAxis axes_[3];
    int columnHash_[2][2];  // by low/high x, then low/high y
};

// The original scalar noise before its range fix: from about -1.05 to 0.99, so generator 1's
// offset of 0.5 and clamp flatten some 5 % of space to 0 or 1 (which generator 2 mends).
double LatticeNoise(const glm::dvec3& p) {
    const LatticeCell cell(p);
    double sum = cell.Term(kScalarNoiseCorners[0]);
    for (int i = 1; i < 8; ++i) sum += cell.Term(kScalarNoiseCorners[i]);
    return sum;
}

// The range fix of generator 2: POV-Ray measured the original noise's extremes as -1.05242
// and 0.988997, and maps that range onto [0, 1].
constexpr double kRangeLow = 1.05242;
constexpr double kRangeScale = 0.48985582;

// ---------------------------------------------------------------------------------------------
// Perlin's gradient noise: generator 3.
//
// A unit gradient at every lattice point (2048 of them, chosen by two levels of permutation);
// each corner contributes gradient . offset, blended by SCurve one axis at a time.

constexpr int kGradientPeriod = 2048;
constexpr int kGradientMask = kGradientPeriod - 1;
// Added to every coordinate before flooring (POV-Ray's ROLLOVER): it keeps ordinary points
// positive, and its fraction keeps integer points off the lattice, where this noise is 0.
constexpr double kGradientShift = 10000000.023157213;

struct GradientLattice {
    std::array<glm::dvec3, kGradientPeriod> gradients;
    std::array<int, kGradientPeriod> permutation;
};

GradientLattice MakeGradientLattice() {
    GradientLattice g;
    // Gradients uniform on the unit sphere: TableRandom(1) draws components in [-1, 1) on a
    // 1/2048 grid until the vector lies inside the unit ball (and not at its centre).
    TableRandom random(1);
    for (glm::dvec3& v : g.gradients) {
        double lengthSquared;
        do {
            for (int j = 0; j < 3; ++j)
                v[j] = static_cast<double>(random.Next15Bits() % (2 * kGradientPeriod) -
                                           kGradientPeriod) /
                       kGradientPeriod;
            lengthSquared = v.x * v.x + v.y * v.y + v.z * v.z;
        } while (lengthSquared > 1.0 || lengthSquared < 1.0e-5);
        const double inverseLength = 1.0 / std::sqrt(lengthSquared);
        v *= inverseLength;
    }
    // The permutation, with the same generator running on. POV-Ray's shuffle visits every
    // other entry from one past the end down to 2. That first entry, past the end, is 0 and is
    // dropped afterwards, so its swap only writes 0 over one entry: this permutation holds 0
    // twice and lacks one number. Reproduced as it is, since its values depend on it.
    for (int i = 0; i < kGradientPeriod; ++i) g.permutation[i] = i;
    g.permutation[random.Next15Bits() % kGradientPeriod] = 0;
    for (int i = kGradientPeriod - 2; i > 0; i -= 2)
        std::swap(g.permutation[i], g.permutation[random.Next15Bits() % kGradientPeriod]);
    return g;
}

const GradientLattice& TheGradientLattice() {
    static const GradientLattice lattice = MakeGradientLattice();
    return lattice;
}

struct GradientAxis {
    int low, high;  // the cell's two lattice numbers, wrapped
    double fromLow, fromHigh;
};

GradientAxis PlaceOnGradientLattice(double x) {
    const double shifted = x + kGradientShift;
    const int low = TruncateToInt(std::floor(shifted));
    GradientAxis a;
    a.low = low & kGradientMask;
    a.high = (a.low + 1) & kGradientMask;
    a.fromLow = shifted - low;
    a.fromHigh = a.fromLow - 1.0;
    return a;
}

double Lerp(double t, double a, double b) {
    return a + t * (b - a);
}

// Perlin's gradient noise: 0 at every lattice point, smooth in between.
double GradientNoise(const glm::dvec3& p) {
    const GradientLattice& g = TheGradientLattice();
    const GradientAxis x = PlaceOnGradientLattice(p.x);
    const GradientAxis y = PlaceOnGradientLattice(p.y);
    const GradientAxis z = PlaceOnGradientLattice(p.z);
    const auto permuted = [&](int i) {
        return g.permutation[static_cast<std::size_t>(i & kGradientMask)];
    };
    const int row0 = permuted(x.low), row1 = permuted(x.high);
    const int col00 = permuted(row0 + y.low), col10 = permuted(row1 + y.low);
    const int col01 = permuted(row0 + y.high), col11 = permuted(row1 + y.high);
    // A corner's gradient . offset.
    const auto corner = [&](int column, int zCell, double dx, double dy, double dz) {
        const glm::dvec3& q =
            g.gradients[static_cast<std::size_t>((column + zCell) & kGradientMask)];
        return dx * q.x + dy * q.y + dz * q.z;
    };
    const double sx = SCurve(x.fromLow), sy = SCurve(y.fromLow), sz = SCurve(z.fromLow);
    const auto plane = [&](int zCell, double dz) {
        const double front = Lerp(sx, corner(col00, zCell, x.fromLow, y.fromLow, dz),
                                  corner(col10, zCell, x.fromHigh, y.fromLow, dz));
        const double back = Lerp(sx, corner(col01, zCell, x.fromLow, y.fromHigh, dz),
                                 corner(col11, zCell, x.fromHigh, y.fromHigh, dz));
        return Lerp(sy, front, back);
    };
    const double low = plane(z.low, z.fromLow);
    const double high = plane(z.high, z.fromHigh);
    return Lerp(sz, low, high);
}

// POV-Ray keeps a turbulence's lambda and omega in single precision (its TURB struct), so the
// layers' scales and weights grow, in double precision, from the nearest floats. Out of float
// range they are infinite, as the conversion gives in IEEE arithmetic (written out here,
// where C++ leaves it undefined).
double RoundToFloat(double v) {
    constexpr double kFirstOverflow = 0x1.ffffffp+127;  // FLT_MAX plus half its last step
    if (std::fabs(v) >= kFirstOverflow) return std::copysign(HUGE_VAL, v);
    return static_cast<float>(v);
}

// The scaling of generator 3 into [0, 1]: POV-Ray's 1.59 and 0.985 correct a bias of its
// tables, leaving a mean of about 0.49.
constexpr double kPerlinScale = 1.59;
constexpr double kPerlinOffset = 0.985;

}  // namespace

NoiseGenerator NoiseGeneratorFromNumber(int n) {
    if (n == 2) return NoiseGenerator::RangeCorrected;
    if (n == 3) return NoiseGenerator::Perlin;
    return NoiseGenerator::Original;
}

double Noise(const glm::dvec3& p, NoiseGenerator generator) {
    switch (generator) {
        case NoiseGenerator::Perlin:
            return ClampToUnit(0.5 * (kPerlinScale * GradientNoise(p) + kPerlinOffset));
        case NoiseGenerator::RangeCorrected:
            return ClampToUnit((LatticeNoise(p) + kRangeLow) * kRangeScale);
        case NoiseGenerator::Original:
            break;
    }
    return ClampToUnit(LatticeNoise(p) + 0.5);
}

glm::dvec3 VectorNoise(const glm::dvec3& p) {
    const LatticeCell cell(p);
    glm::dvec3 sum = cell.VectorTerm(kVectorNoiseCorners[0]);
    for (int i = 1; i < 8; ++i) sum += cell.VectorTerm(kVectorNoiseCorners[i]);
    return sum;
}

double Turbulence(const glm::dvec3& p, int octaves, double lambda, double omega,
                  NoiseGenerator generator) {
    // Generators 2 and 3 recentre each layer (2 * noise - 0.5); only the first is clamped.
    const bool recentred = generator != NoiseGenerator::Original;
    const auto layer = [&](const glm::dvec3& q) {
        const double n = Noise(q, generator);
        return recentred ? 2.0 * n - 0.5 : n;
    };
    double value = layer(p);
    if (recentred) value = std::min(std::max(value, 0.0), 1.0);
    const double lambdaAsStored = RoundToFloat(lambda), omegaAsStored = RoundToFloat(omega);
    double scale = lambdaAsStored, weight = omegaAsStored;
    for (int octave = 2; octave <= octaves; ++octave) {
        value += weight * layer(p * scale);
        scale *= lambdaAsStored;
        weight *= omegaAsStored;
    }
    return value;
}

glm::dvec3 VectorTurbulence(const glm::dvec3& p, int octaves, double lambda, double omega) {
    glm::dvec3 value = VectorNoise(p);
    const double lambdaAsStored = RoundToFloat(lambda), omegaAsStored = RoundToFloat(omega);
    double scale = lambdaAsStored, weight = omegaAsStored;
    for (int octave = 2; octave <= octaves; ++octave) {
        value += weight * VectorNoise(p * scale);
        scale *= lambdaAsStored;
        weight *= omegaAsStored;
    }
    return value;
}

int LatticeHash3(int a, int b, int c) {
    return kLatticeHash[(kLatticeHash[(kLatticeHash[a & kLatticeMask] ^ (b & kLatticeMask))] ^
                         (c & kLatticeMask))];
}

}  // namespace nsc::texture
