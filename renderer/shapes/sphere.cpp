#include "renderer/shapes/sphere.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> SphereShape::Create(const scene::Sphere& s) {
    return std::make_unique<SphereShape>(s.center, s.radius);
}

Bounds3 SphereShape::ObjectBounds() const {
    double r = std::abs(radius_);
    return Bounds3(center_ - glm::dvec3(r), center_ + glm::dvec3(r));
}

int SphereShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    glm::dvec3 oc = ray.origin - center_;
    double a = glm::dot(ray.direction, ray.direction);
    if (a == 0.0) return 0;
    double b = glm::dot(oc, ray.direction);
    // Discriminant from the distance of the centre to the ray (pbrt-v4): no cancellation
    // between |oc|^2 and r^2 when the ray starts far away.
    glm::dvec3 f = oc - (b / a) * ray.direction;
    double r2 = radius_ * radius_;
    double disc = r2 - glm::dot(f, f);
    if (disc < 0.0) return 0;
    double root = std::sqrt(a * disc);
    double q = (b < 0) ? -b + root : -b - root;
    double c = glm::dot(oc, oc) - r2;
    double t0 = q / a, t1 = (q != 0.0) ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    int n = 0;
    for (double t : {t0, t1}) {
        if (t > tMin && t < tMax) {
            glm::dvec3 p = ray.At(t) - center_;
            glm::dvec3 d = p / radius_;
            double u = std::atan2(d.z, d.x) / (2 * M_PI);
            double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / M_PI;
            PushHit(out, n, maxHits, t, p, {u < 0 ? u + 1 : u, v});
        }
        if (t0 == t1) break;
    }
    return n;
}

bool SphereShape::Inside(const glm::dvec3& p) const {
    glm::dvec3 d = p - center_;
    return glm::dot(d, d) < radius_ * radius_;
}

}  // namespace nsc::shapes
