#include "renderer/shapes/box.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> BoxShape::Create(const scene::Box& s) {
    return std::make_unique<BoxShape>(s.corner1, s.corner2);
}

glm::dvec2 BoxShape::FaceUv(const glm::dvec3& point, int axis, double sign) const {
    // POV-Ray's Box::UVCoord: the six faces unfolded as a cube environment map, the point
    // first normalised to the box ([0, 1] on each axis), so no face is mirrored from outside.
    glm::dvec3 p = point - box_.min;
    const glm::dvec3 size = box_.max - box_.min;
    for (int a = 0; a < 3; ++a) p[a] = size[a] != 0.0 ? p[a] / size[a] : 0.0;
    switch (axis * 2 + (sign > 0 ? 1 : 0)) {
        case 0:  // min x
            return {p.z / 4.0, 1.0 / 3.0 + p.y / 3.0};
        case 1:  // max x
            return {3.0 / 4.0 - p.z / 4.0, 1.0 / 3.0 + p.y / 3.0};
        case 2:  // min y
            return {1.0 / 4.0 + p.x / 4.0, p.z / 3.0};
        case 3:  // max y
            return {1.0 / 4.0 + p.x / 4.0, 3.0 / 3.0 - p.z / 3.0};
        case 4:  // min z
            return {1.0 - p.x / 4.0, 1.0 / 3.0 + p.y / 3.0};
        default:  // max z
            return {1.0 / 4.0 + p.x / 4.0, 1.0 / 3.0 + p.y / 3.0};
    }
}

int BoxShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double tNear = -math::kInfinity, tFar = math::kInfinity;
    int axisNear = -1, axisFar = -1;
    double signNear = 0, signFar = 0;
    for (int a = 0; a < 3; ++a) {
        double d = ray.direction[a];
        if (d == 0.0) {
            if (ray.origin[a] < box_.min[a] || ray.origin[a] > box_.max[a]) return 0;
            continue;
        }
        double t0 = (box_.min[a] - ray.origin[a]) / d;
        double t1 = (box_.max[a] - ray.origin[a]) / d;
        double s0 = -1, s1 = 1;  // outward normal sign of the face at t0, t1
        if (t0 > t1) {
            std::swap(t0, t1);
            std::swap(s0, s1);
        }
        if (t0 > tNear) {
            tNear = t0;
            axisNear = a;
            signNear = s0;
        }
        if (t1 < tFar) {
            tFar = t1;
            axisFar = a;
            signFar = s1;
        }
    }
    if (tNear > tFar) return 0;
    int n = 0;
    if (axisNear >= 0 && tNear > tMin && tNear < tMax) {
        glm::dvec3 nrm(0.0);
        nrm[axisNear] = signNear;
        PushHit(out, n, maxHits, tNear, nrm, FaceUv(ray.At(tNear), axisNear, signNear));
    }
    if (axisFar >= 0 && tFar > tMin && tFar < tMax && tFar != tNear) {
        glm::dvec3 nrm(0.0);
        nrm[axisFar] = signFar;
        PushHit(out, n, maxHits, tFar, nrm, FaceUv(ray.At(tFar), axisFar, signFar));
    }
    return n;
}

bool BoxShape::Inside(const glm::dvec3& p) const {
    return p.x > box_.min.x && p.x < box_.max.x && p.y > box_.min.y && p.y < box_.max.y &&
           p.z > box_.min.z && p.z < box_.max.z;
}

}  // namespace nsc::shapes
