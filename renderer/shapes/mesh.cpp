#include "renderer/shapes/mesh.h"

#include <cmath>

#include "renderer/shapes/triangle.h"

namespace nsc::shapes {

std::unique_ptr<Shape> MeshShape::Create(const scene::Mesh& s) {
    auto mesh = std::make_unique<MeshShape>(s.vertices, s.normals, s.indices, s.uvs);
    if (s.hasInsideVector) mesh->SetInsideVector(s.insideVector);
    if (!s.faceTextures.empty()) mesh->SetFaceTextures(s.faceTextures);
    if (!s.cornerTextures.empty()) mesh->SetCornerTextures(s.cornerTextures);
    return mesh;
}

MeshShape::MeshShape(std::vector<glm::dvec3> vertices, std::vector<glm::dvec3> normals,
                     const std::vector<std::uint32_t>& indices, std::vector<glm::dvec2> uvs)
    : vertices_(std::move(vertices)), normals_(std::move(normals)), uvs_(std::move(uvs)) {
    if (normals_.size() != vertices_.size()) normals_.clear();
    if (uvs_.size() != vertices_.size()) uvs_.clear();
    std::vector<Bounds3> bounds;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        std::uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
        if (a >= vertices_.size() || b >= vertices_.size() || c >= vertices_.size()) continue;
        glm::dvec3 ng = glm::cross(vertices_[b] - vertices_[a], vertices_[c] - vertices_[a]);
        if (!(glm::dot(ng, ng) > 0)) continue;
        tris_.insert(tris_.end(), {a, b, c});
        kept_.push_back(static_cast<std::uint32_t>(i / 3));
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
    // POV-Ray's orientation, as for a lone triangle (triangle.cpp).
    glm::dvec3 ng =
        glm::cross(vertices_[idx[2]] - vertices_[idx[0]], vertices_[idx[1]] - vertices_[idx[0]]);
    glm::dvec3 ns(0.0);
    if (!normals_.empty()) {
        glm::dvec3 n[3] = {normals_[idx[0]], normals_[idx[1]], normals_[idx[2]]};
        ns = SmoothShadingNormal(glm::normalize(ng), n, b1, b2);
    }
    // The (u, v) of uv_vectors, blended as the point is; without them POV-Ray's is (0, 0)
    // (parity scene 967).
    const glm::dvec2 uv =
        uvs_.empty() ? glm::dvec2(0.0)
                     : (1 - b1 - b2) * uvs_[idx[0]] + b1 * uvs_[idx[1]] + b2 * uvs_[idx[2]];
    const int part = faceTexture_.empty() ? -1 : faceTexture_[tri];
    LocalHit hit{t, ng, ns, uv, part};
    if (!cornerTexture_.empty() && cornerTexture_[3 * tri] >= 0) {
        // POV-Ray's weight of a corner is 1 minus how far the point lies from it towards the
        // opposite edge: the barycentric weight.
        for (int k = 0; k < 3; ++k) hit.cornerPart[k] = cornerTexture_[3 * tri + k];
        hit.cornerWeight = glm::vec3(static_cast<float>(1 - b1 - b2), static_cast<float>(b1),
                                     static_cast<float>(b2));
    }
    return hit;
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
        bestTri = tri;
        bt = t;
        bb1 = b1;
        bb2 = b2;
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
        if (n < maxHits && IntersectTriangle(ray, vertices_[idx[0]], vertices_[idx[1]],
                                             vertices_[idx[2]], tMin, tMax, &t, &b1, &b2))
            out[n++] = MakeHit(tri, t, b1, b2);
        return false;
    });
    return n;
}

void MeshShape::SetFaceTextures(const std::vector<std::int32_t>& faceTextures) {
    faceTexture_.clear();
    for (const std::uint32_t given : kept_)
        faceTexture_.push_back(given < faceTextures.size() ? faceTextures[given] : -1);
}

void MeshShape::SetCornerTextures(const std::vector<std::int32_t>& cornerTextures) {
    cornerTexture_.clear();
    bool mixed = false;
    for (const std::uint32_t given : kept_) {
        std::int32_t c[3] = {-1, -1, -1};
        if (3 * given + 2 < cornerTextures.size()) {
            const std::int32_t* in = &cornerTextures[3 * given];
            if (in[0] != in[1] || in[0] != in[2]) {
                c[0] = in[0];
                c[1] = in[1];
                c[2] = in[2];
                mixed = true;
            }
        }
        cornerTexture_.insert(cornerTexture_.end(), c, c + 3);
    }
    if (!mixed) cornerTexture_.clear();
}

bool MeshShape::Inside(const glm::dvec3& p) const {
    if (!solid_) return false;
    const Ray ray{p, insideVector_};
    int crossings = 0;
    double far = math::kInfinity;
    bvh_.Traverse(ray, 0.0, far, [&](std::uint32_t tri, double&) {
        const std::uint32_t* idx = &tris_[3 * tri];
        double t, b1, b2;
        if (IntersectTriangle(ray, vertices_[idx[0]], vertices_[idx[1]], vertices_[idx[2]], 0.0,
                              math::kInfinity, &t, &b1, &b2))
            ++crossings;
        return false;
    });
    return crossings % 2 == 1;
}

}  // namespace nsc::shapes
