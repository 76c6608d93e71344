// Axis-aligned bounds in double precision, used by the NURBS kernel for control-hull boxes.
//
// Design note. The kernel needs only a box that grows by points and unions; it lives here so
// renderer/nurbs/ depends on nothing but GLM. A default-constructed box is empty (lo > hi).
#pragma once

#include <algorithm>
#include <limits>

#include <glm/vec3.hpp>

namespace nsc::nurbs {

/// \brief An axis-aligned box; empty when lo > hi on any axis.
struct Bounds3 {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

    bool Empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    void Extend(const glm::dvec3& p) {
        lo = glm::dvec3(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
        hi = glm::dvec3(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
    }
    void Extend(const Bounds3& b) {
        if (b.Empty()) return;
        Extend(b.lo);
        Extend(b.hi);
    }
    glm::dvec3 Diagonal() const { return Empty() ? glm::dvec3(0) : hi - lo; }
    glm::dvec3 Center() const { return 0.5 * (lo + hi); }
    bool Contains(const glm::dvec3& p) const {
        return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z &&
               p.z <= hi.z;
    }
};

}  // namespace nsc::nurbs
