// crackle: a Voronoi pattern of one random nucleus per unit cube. The value is the form's
// weighted sum of the distances to the nearest three nuclei (in the pattern's metric, each
// distance raised by the offset), clamped to [0, 1]; `solid` gives the noise at the nearest
// nucleus instead, one flat value per cell.
//
// The nearest three nuclei lie in the point's cube or within a "knight's move" of it: the 81
// cubes offset by -2..2 on each axis with at most one offset of magnitude 2. They are visited
// in POV-Ray's order, so that ties break as there.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/cell_random.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

struct CubeOffset {
    int x, y, z;
};

constexpr std::array<CubeOffset, 81> MakeNeighbourCubes() {
    std::array<CubeOffset, 81> cubes{};
    std::size_t n = 0;
    for (int x = -2; x <= 2; ++x)
        for (int y = -2; y <= 2; ++y)
            for (int z = -2; z <= 2; ++z)
                if ((x == 2 || x == -2) + (y == 2 || y == -2) + (z == 2 || z == -2) <= 1)
                    cubes[n++] = {x, y, z};
    return cubes;
}
constexpr std::array<CubeOffset, 81> kNeighbourCubes = MakeNeighbourCubes();

}  // namespace

double CrackleValue(const glm::dvec3& p, const scene::Pattern& pattern, int generator) {
    constexpr double kEpsilon = 1.0e-10;
    const int fx = static_cast<int>(std::floor(p.x - kEpsilon));
    const int fy = static_cast<int>(std::floor(p.y - kEpsilon));
    const int fz = static_cast<int>(std::floor(p.z - kEpsilon));
    const double metric = pattern.crackleMetric;
    const bool square = metric == 2.0;
    const bool unity = metric == 1.0;
    auto distance = [&](const glm::dvec3& d) {
        if (square) return d.x * d.x + d.y * d.y + d.z * d.z;
        if (unity) return std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
        return std::pow(std::fabs(d.x), metric) + std::pow(std::fabs(d.y), metric) +
               std::pow(std::fabs(d.z), metric);
    };

    std::array<glm::dvec3, 81> nuclei;
    for (std::size_t i = 0; i < nuclei.size(); ++i) {
        const CubeOffset& c = kNeighbourCubes[i];
        nuclei[i] = CellNucleus(fx + c.x, fy + c.y, fz + c.z);
    }

    // The nearest three, kept sorted d1 <= d2 <= d3, seeded with the first three in
    // POV-Ray's order of comparisons.
    double d1 = distance(nuclei[0] - p);
    double d2 = distance(nuclei[1] - p);
    double d3 = distance(nuclei[2] - p);
    std::size_t nearest = 0;
    if (d2 < d1) {
        std::swap(d1, d2);
        nearest = 1;
    }
    if (d3 < d1) {
        std::swap(d1, d3);
        nearest = 2;
    }
    if (d3 < d2) std::swap(d2, d3);
    for (std::size_t i = 3; i < nuclei.size(); ++i) {
        const double d = distance(nuclei[i] - p);
        if (d < d1) {
            d3 = d2;
            d2 = d1;
            d1 = d;
            nearest = i;
        } else if (d < d2) {
            d3 = d2;
            d2 = d;
        } else if (d < d3) {
            d3 = d;
        }
    }

    const double offset = pattern.crackleOffset;
    if (offset != 0.0) {
        const double add = square ? offset * offset : unity ? offset : std::pow(offset, metric);
        d1 += add;
        d2 += add;
        d3 += add;
    }

    const glm::dvec3& form = pattern.crackleForm;
    double value;
    if (pattern.crackleSolid) {
        value = Noise(nuclei[nearest], NoiseGeneratorFromNumber(generator));
    } else if (square) {
        value = form.x * std::sqrt(d1) + form.y * std::sqrt(d2) + form.z * std::sqrt(d3);
    } else if (unity) {
        value = form.x * d1 + form.y * d2 + form.z * d3;
    } else {
        value = form.x * std::pow(d1, 1.0 / metric) + form.y * std::pow(d2, 1.0 / metric) +
                form.z * std::pow(d3, 1.0 / metric);
    }
    return std::max(std::min(value, 1.0), 0.0);
}

}  // namespace nsc::texture::patterns
