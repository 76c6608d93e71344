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

glm::dvec2 SphereShape::SphereUv(const glm::dvec3& fromCentre) {
    // POV-Ray's Sphere::UVCoord: u the longitude from +x towards +z, v = 0.5 + latitude / pi
    // (1 at the north pole), in its arccosine form; u = 0 at the poles.
    const double len = glm::length(fromCentre);
    if (len == 0.0) return glm::dvec2(0.0);
    const glm::dvec3 d = fromCentre / len;
    const double v = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / M_PI;
    const double xz = d.x * d.x + d.z * d.z;
    if (!(xz > 1.0e-10)) return {0.0, v};
    const double r = std::sqrt(xz);
    double theta = d.z == 0.0 ? (d.x > 0 ? 0.0 : M_PI) : std::acos(std::clamp(d.x / r, -1.0, 1.0));
    if (d.z < 0.0) theta = 2 * M_PI - theta;
    return {theta / (2 * M_PI), v};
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
            PushHit(out, n, maxHits, t, p, SphereUv(p));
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
