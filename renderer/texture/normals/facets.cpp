// facets: the normal snapped to the nearest of random points, one in each unit cell of
// (normal / size): a curved surface looks cut into flat faces. With coords, the cells are laid
// in space (the point / size) instead and the nearest point's vector noise, less its part
// along the normal, tilts the normal by `coords` (POV-Ray's facets normal). The random point
// of a cell is POV-Ray's PickInCube: the cell's lattice hash indexes POV-Ray's table of
// uniform numbers (the first 32768 of the Mersenne Twister at its default seed, over 2^32).
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "renderer/texture/noise.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

namespace {

constexpr std::size_t kRandomCount = 32768;
constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

const std::array<double, kRandomCount>& PatternRandoms() {
    static const std::array<double, kRandomCount> table = [] {
        std::array<double, kRandomCount> t{};
        std::mt19937 engine;  // the default seed, 5489, as boost's
        for (double& v : t) v = static_cast<double>(engine()) / 4294967296.0;
        return t;
    }();
    return table;
}

glm::dvec3 PickInCube(const glm::dvec3& v) {
    const glm::dvec3 cell{std::floor(v.x - kEpsilon), std::floor(v.y - kEpsilon),
                          std::floor(v.z - kEpsilon)};
    const std::size_t seed = static_cast<std::size_t>(
        LatticeHash3(static_cast<int>(cell.x), static_cast<int>(cell.y), static_cast<int>(cell.z)));
    const std::array<double, kRandomCount>& r = PatternRandoms();
    return cell + glm::dvec3(r[seed], r[seed + 1], r[seed + 2]);
}

double Distance(const glm::dvec3& d, double metric) {
    if (metric == 2.0) return d.x * d.x + d.y * d.y + d.z * d.z;
    if (metric == 1.0) return d.x + d.y + d.z;  // POV-Ray's, without the magnitudes
    return std::pow(std::fabs(d.x), metric) + std::pow(std::fabs(d.y), metric) +
           std::pow(std::fabs(d.z), metric);
}

}  // namespace

void Facets(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise&, glm::dvec3& n) {
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (length > 0.0) n /= length;
    const double scale = normal.facetsSize < 1e-6 ? 1e6 : 1.0 / normal.facetsSize;
    const glm::dvec3 v = (normal.facetsCoords != 0.0 ? p : n) * scale;
    // The cells a "knight's move" around v's (at most one coordinate 2 away): the nearest
    // random point lies in one of them.
    bool first = true;
    double best = 0.0;
    glm::dvec3 nearest(0.0);
    for (int dx = -2; dx <= 2; ++dx) {
        for (int dy = -2; dy <= 2; ++dy) {
            for (int dz = -2; dz <= 2; ++dz) {
                if ((std::abs(dx) == 2) + (std::abs(dy) == 2) + (std::abs(dz) == 2) > 1) continue;
                const glm::dvec3 point = PickInCube(v + glm::dvec3(dx, dy, dz));
                const double d = Distance(point - v, normal.facetsMetric);
                if (first || d < best) {
                    best = d;
                    nearest = point;
                    first = false;
                }
            }
        }
    }
    if (normal.facetsCoords != 0.0) {
        glm::dvec3 tilt = VectorNoise(nearest);
        tilt -= n * (tilt.x * n.x + tilt.y * n.y + tilt.z * n.z);
        n += normal.facetsCoords * tilt;
    } else {
        n = nearest;
    }
}

}  // namespace nsc::texture::normals
