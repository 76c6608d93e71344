// Rays and axis-aligned bounds, the two value types every intersection routine shares.
//
// Design note. A Ray keeps its direction unnormalised on purpose: transforming a world ray into
// object space keeps the same parameter t, so hits found in object space need no rescaling.
// Camera rays are normalised in world space, which makes t the distance (the Z AOV).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace nsc::math {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, 1.0};
    glm::dvec3 At(double t) const { return origin + t * direction; }
};

/// Largest absolute coordinate: the scale that floating-point error of a point grows with.
inline double MaxAbs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

/// \brief An axis-aligned box; empty when min > max.
struct Bounds3 {
    glm::dvec3 min{kInfinity}, max{-kInfinity};

    Bounds3() = default;
    Bounds3(const glm::dvec3& a, const glm::dvec3& b) : min(glm::min(a, b)), max(glm::max(a, b)) {}

    bool Empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    bool Finite() const {
        return std::isfinite(min.x) && std::isfinite(min.y) && std::isfinite(min.z) &&
               std::isfinite(max.x) && std::isfinite(max.y) && std::isfinite(max.z);
    }
    void Extend(const glm::dvec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void Extend(const Bounds3& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    glm::dvec3 Centroid() const { return 0.5 * (min + max); }
    glm::dvec3 Diagonal() const { return max - min; }
    double SurfaceArea() const {
        if (Empty()) return 0.0;
        glm::dvec3 d = Diagonal();
        return 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
    int MaxExtentAxis() const {
        glm::dvec3 d = Diagonal();
        return (d.x > d.y && d.x > d.z) ? 0 : (d.y > d.z ? 1 : 2);
    }
    bool Contains(const glm::dvec3& p) const {
        return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
               p.z <= max.z;
    }
    glm::dvec3 Corner(int i) const {
        return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
    }

    /// Slab test with a precomputed reciprocal direction. The interval is widened by a few ulps
    /// so that rays grazing a face (and flat boxes of zero thickness) are never lost.
    bool IntersectP(const glm::dvec3& origin, const glm::dvec3& invDir, double tMin,
                    double tMax) const {
        for (int a = 0; a < 3; ++a) {
            double t0 = (min[a] - origin[a]) * invDir[a];
            double t1 = (max[a] - origin[a]) * invDir[a];
            if (t0 > t1) std::swap(t0, t1);
            // NaN (0 * inf for a ray in the slab plane) keeps the old interval.
            t1 *= 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
            if (t0 > tMin) tMin = t0;
            if (t1 < tMax) tMax = t1;
            if (tMin > tMax) return false;
        }
        return true;
    }
};

inline Bounds3 Union(Bounds3 a, const Bounds3& b) {
    a.Extend(b);
    return a;
}

}  // namespace nsc::math
