#include "renderer/shapes/triangle.h"

#include <cmath>

namespace nsc::shapes {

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

namespace {

glm::dvec3 ShadingNormal(const glm::dvec3& ng, const glm::dvec3* n, double b1, double b2) {
    glm::dvec3 ns = (1 - b1 - b2) * n[0] + b1 * n[1] + b2 * n[2];
    double len = glm::length(ns);
    if (!(len > 0)) return glm::dvec3(0.0);
    ns /= len;
    return glm::dot(ns, ng) < 0 ? -ns : ns;
}

}  // namespace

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

int TriangleShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    double t, b1, b2;
    if (maxHits < 1 || !IntersectTriangle(ray, p_[0], p_[1], p_[2], tMin, tMax, &t, &b1, &b2)) return 0;
    glm::dvec3 ng = glm::cross(p_[1] - p_[0], p_[2] - p_[0]);
    out[0] = LocalHit{t, ng, smooth_ ? ShadingNormal(glm::normalize(ng), n_, b1, b2) : glm::dvec3(0.0),
                      {b1, b2}};
    return 1;
}

MeshShape::MeshShape(std::vector<glm::dvec3> vertices, std::vector<glm::dvec3> normals,
                     const std::vector<std::uint32_t>& indices)
    : vertices_(std::move(vertices)), normals_(std::move(normals)) {
    if (normals_.size() != vertices_.size()) normals_.clear();
    std::vector<Bounds3> bounds;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        std::uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
        if (a >= vertices_.size() || b >= vertices_.size() || c >= vertices_.size()) continue;
        glm::dvec3 ng = glm::cross(vertices_[b] - vertices_[a], vertices_[c] - vertices_[a]);
        if (!(glm::dot(ng, ng) > 0)) continue;
        tris_.insert(tris_.end(), {a, b, c});
        Bounds3 bb;
        bb.Extend(vertices_[a]);
        bb.Extend(vertices_[b]);
        bb.Extend(vertices_[c]);
        bounds.push_back(bb);
    }
    bvh_.Build(bounds, 4);
}

LocalHit MeshShape::MakeHit(std::uint32_t tri, double t, double b1, double b2) const {
    const std::uint32_t* idx = &tris_[3 * tri];
    glm::dvec3 ng = glm::cross(vertices_[idx[1]] - vertices_[idx[0]], vertices_[idx[2]] - vertices_[idx[0]]);
    glm::dvec3 ns(0.0);
    if (!normals_.empty()) {
        glm::dvec3 n[3] = {normals_[idx[0]], normals_[idx[1]], normals_[idx[2]]};
        ns = ShadingNormal(glm::normalize(ng), n, b1, b2);
    }
    return LocalHit{t, ng, ns, {b1, b2}};
}

bool MeshShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    std::uint32_t bestTri = 0;
    double bt = 0, bb1 = 0, bb2 = 0;
    bool found = bvh_.Traverse(ray, tMin, tMax, [&](std::uint32_t tri, double& tFar) {
        const std::uint32_t* idx = &tris_[3 * tri];
        double t, b1, b2;
        if (!IntersectTriangle(ray, vertices_[idx[0]], vertices_[idx[1]], vertices_[idx[2]], tMin,
                               tFar, &t, &b1, &b2))
            return false;
        tFar = t;
        bestTri = tri; bt = t; bb1 = b1; bb2 = b2;
        return true;
    });
    if (found) *hit = MakeHit(bestTri, bt, bb1, bb2);
    return found;
}

int MeshShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const {
    int n = 0;
    double far = tMax;
    bvh_.Traverse(ray, tMin, far, [&](std::uint32_t tri, double&) {
        const std::uint32_t* idx = &tris_[3 * tri];
        double t, b1, b2;
        if (n < maxHits &&
            IntersectTriangle(ray, vertices_[idx[0]], vertices_[idx[1]], vertices_[idx[2]], tMin, tMax,
                              &t, &b1, &b2))
            out[n++] = MakeHit(tri, t, b1, b2);
        return false;
    });
    return n;
}

}  // namespace nsc::shapes
