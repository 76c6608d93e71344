// POV-Ray's mesh: triangles (smooth when it has normals) under a BVH of their own.
//
// Design note. Like a triangle, a mesh has no inside (POV-Ray's mesh without inside_vector):
// in CSG it contributes surfaces only.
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
              const std::vector<std::uint32_t>& indices);
    Bounds3 ObjectBounds() const override { return bvh_.RootBounds(); }
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3&) const override { return false; }
    size_t TriangleCount() const { return tris_.size() / 3; }

  private:
    LocalHit MakeHit(std::uint32_t tri, double t, double b1, double b2) const;
    std::vector<glm::dvec3> vertices_, normals_;
    std::vector<std::uint32_t> tris_;  // three vertex indices per kept triangle, flattened / 3
    accel::Bvh bvh_;
};

}  // namespace nsc::shapes
