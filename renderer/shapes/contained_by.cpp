#include "renderer/shapes/contained_by.h"

#include <cmath>

namespace nsc::shapes {

namespace {

constexpr double kBoundHuge = 2.0e10;     // POV-Ray's BOUND_HUGE: the longest span searched
constexpr double kEpsilon = 1e-10;        // POV-Ray's EPSILON
constexpr double kDepthTolerance = 1e-6;  // POV-Ray's DEPTH_TOLERANCE (box exits)

bool IntersectSphere(const scene::ContainedBy& c, const math::Ray& ray, ContainerSpan& span) {
    // POV-Ray intersects the sphere along the unit direction, then rescales the depths.
    const glm::dvec3& o = ray.origin;
    const glm::dvec3& d = ray.direction;
    const double len = glm::length(d);
    if (!(len > 0)) return false;
    const glm::dvec3 u = d / len;
    const glm::dvec3 toCenter = c.center - o;
    const double r2 = c.radius * c.radius;
    const double oc2 = glm::dot(toCenter, toCenter);
    const double closest = glm::dot(toCenter, u);
    if (oc2 >= r2 && closest < kEpsilon) return false;
    const double halfChord2 = r2 - oc2 + closest * closest;
    if (!(halfChord2 > kEpsilon)) return false;
    const double half = std::sqrt(halfChord2);
    span.t1 = (closest - half) / len;
    span.t2 = (closest + half) / len;
    span.n1 = o + span.t1 * d - c.center;
    span.n2 = o + span.t2 * d - c.center;
    return true;
}

bool IntersectBox(const scene::ContainedBy& c, const math::Ray& ray, ContainerSpan& span) {
    const glm::dvec3& o = ray.origin;
    const glm::dvec3& d = ray.direction;
    double lo = 0.0, hi = kBoundHuge;
    int sideLo = -1, sideHi = -1;  // axis * 2 + (1 at the upper corner)
    for (int a = 0; a < 3; ++a) {
        const double lower = c.corner1[a], upper = c.corner2[a];
        if (d[a] < -kEpsilon || d[a] > kEpsilon) {
            const bool down = d[a] < 0;
            const double tNear = ((down ? upper : lower) - o[a]) / d[a];
            const double tFar = ((down ? lower : upper) - o[a]) / d[a];
            if (tFar < lo) return false;
            if (tFar <= hi) {
                hi = tFar;
                sideHi = a * 2 + (down ? 0 : 1);
            }
            if (tNear >= lo) {
                if (tNear > hi) return false;
                lo = tNear;
                sideLo = a * 2 + (down ? 1 : 0);
            }
        } else if (o[a] < lower || o[a] > upper) {
            return false;
        }
    }
    if (hi < kDepthTolerance) return false;
    auto faceNormal = [](int side) {
        glm::dvec3 n(0.0);
        if (side >= 0) n[side / 2] = side % 2 ? 1.0 : -1.0;
        return n;
    };
    span.t1 = lo;
    span.t2 = hi;
    span.n1 = faceNormal(sideLo);
    span.n2 = faceNormal(sideHi);
    return true;
}

}  // namespace

bool IntersectContainer(const scene::ContainedBy& c, const math::Ray& ray, ContainerSpan& span) {
    return c.kind == scene::ContainedBy::Kind::Sphere ? IntersectSphere(c, ray, span)
                                                      : IntersectBox(c, ray, span);
}

bool InsideContainer(const scene::ContainedBy& c, const glm::dvec3& p) {
    if (c.kind == scene::ContainedBy::Kind::Sphere) {
        const glm::dvec3 d = p - c.center;
        return glm::dot(d, d) <= c.radius * c.radius;
    }
    return p.x >= c.corner1.x && p.x <= c.corner2.x && p.y >= c.corner1.y && p.y <= c.corner2.y &&
           p.z >= c.corner1.z && p.z <= c.corner2.z;
}

math::Bounds3 ContainerBounds(const scene::ContainedBy& c) {
    if (c.kind == scene::ContainedBy::Kind::Sphere)
        return math::Bounds3(c.center - glm::dvec3(std::fabs(c.radius)),
                             c.center + glm::dvec3(std::fabs(c.radius)));
    return math::Bounds3(c.corner1, c.corner2);
}

}  // namespace nsc::shapes
