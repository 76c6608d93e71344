// POV-Ray's mesh: triangles (smooth when it has normals) under a BVH of their own.
//
// Design note. Like a triangle, a mesh has no inside unless it has an inside_vector: in CSG it
// contributes surfaces only. With one, a point is inside when the ray from it along that
// vector crosses the mesh an odd number of times (POV-Ray's test; the vector is chosen by the
// user so that it does not run along a face).
#pragma once

#include <memory>
#include <vector>

#include "renderer/accel/bvh.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

class MeshShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Mesh& s);
    /// Degenerate triangles and out-of-range indices are dropped.
    MeshShape(std::vector<glm::dvec3> vertices, std::vector<glm::dvec3> normals,
              const std::vector<std::uint32_t>& indices, std::vector<glm::dvec2> uvs = {});
    /// Makes the mesh a solid: Inside counts the crossings along `direction`.
    /// The texture of each triangle given (an index into the object's part materials, -1 none).
    void SetFaceTextures(const std::vector<std::int32_t>& faceTextures);
    /// The textures of each given triangle's corners, three per triangle (parts as above);
    /// a triangle whose corners differ mixes them by the hit's barycentric weights.
    void SetCornerTextures(const std::vector<std::int32_t>& cornerTextures);
    void SetInsideVector(const glm::dvec3& direction) {
        insideVector_ = direction;
        solid_ = true;
    }
    Bounds3 ObjectBounds() const override { return bvh_.RootBounds(); }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;
    size_t TriangleCount() const { return tris_.size() / 3; }

  private:
    LocalHit MakeHit(std::uint32_t tri, double t, double b1, double b2) const;
    std::vector<glm::dvec3> vertices_, normals_;
    std::vector<glm::dvec2> uvs_;  ///< empty, or one per vertex (uv_vectors)
    glm::dvec3 insideVector_{0, 0, 1};
    bool solid_ = false;
    std::vector<std::uint32_t> kept_;        ///< the given triangle each kept one is
    std::vector<std::int32_t> faceTexture_;  ///< per kept triangle; empty: none
    /// Three per kept triangle, or empty; a triangle of one texture has -1s (not mixed).
    std::vector<std::int32_t> cornerTexture_;
    std::vector<std::uint32_t> tris_;  // three vertex indices per kept triangle, flattened / 3
    accel::Bvh bvh_;
};

}  // namespace nsc::shapes
