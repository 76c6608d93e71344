#include "renderer/shapes/triangle.h"

#include <cmath>

namespace nsc::shapes {

std::unique_ptr<Shape> TriangleShape::Create(const scene::Triangle& s) {
    return std::make_unique<TriangleShape>(s.p[0], s.p[1], s.p[2]);
}

std::unique_ptr<Shape> TriangleShape::Create(const scene::SmoothTriangle& s) {
    return std::make_unique<TriangleShape>(s.p[0], s.p[1], s.p[2], s.n[0], s.n[1], s.n[2]);
}

bool IntersectTriangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                       const glm::dvec3& p2, double tMin, double tMax, double* t, double* b1,
                       double* b2) {
    glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    glm::dvec3 pv = glm::cross(ray.direction, e2);
    double det = glm::dot(e1, pv);
    if (det == 0.0 || !std::isfinite(det)) return false;
    double inv = 1.0 / det;
    glm::dvec3 tv = ray.origin - p0;
    double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    glm::dvec3 qv = glm::cross(tv, e1);
    double v = glm::dot(ray.direction, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    double tt = glm::dot(e2, qv) * inv;
    if (!(tt > tMin && tt < tMax)) return false;
    *t = tt;
    *b1 = u;
    *b2 = v;
    return true;
}

glm::dvec3 SmoothShadingNormal(const glm::dvec3& ng, const glm::dvec3* n, double b1, double b2) {
    glm::dvec3 ns = (1 - b1 - b2) * n[0] + b1 * n[1] + b2 * n[2];
    double len = glm::length(ns);
    if (!(len > 0)) return glm::dvec3(0.0);
    ns /= len;
    return glm::dot(ns, ng) < 0 ? -ns : ns;
}

TriangleShape::TriangleShape(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2)
    : p_{p0, p1, p2}, n_{}, smooth_(false) {}

TriangleShape::TriangleShape(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                             const glm::dvec3& n0, const glm::dvec3& n1, const glm::dvec3& n2)
    : p_{p0, p1, p2}, n_{n0, n1, n2}, smooth_(true) {}

Bounds3 TriangleShape::ObjectBounds() const {
    Bounds3 b;
    for (const auto& p : p_) b.Extend(p);
    return b;
}

int TriangleShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                        int maxHits) const {
    double t, b1, b2;
    if (maxHits < 1 || !IntersectTriangle(ray, p_[0], p_[1], p_[2], tMin, tMax, &t, &b1, &b2))
        return 0;
    // POV-Ray's orientation, (p0 - p1) x (p2 - p1), which its trace() reports.
    glm::dvec3 ng = glm::cross(p_[2] - p_[0], p_[1] - p_[0]);
    out[0] =
        LocalHit{t,
                 ng,
                 smooth_ ? SmoothShadingNormal(glm::normalize(ng), n_, b1, b2) : glm::dvec3(0.0),
                 {b1, b2}};
    return 1;
}

}  // namespace nsc::shapes
