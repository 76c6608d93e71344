// Triangles, smooth triangles and meshes (a mesh keeps its own BVH over its triangles).
//
// Design note. Triangles have no inside (POV-Ray's triangle and mesh without inside_vector),
// so in CSG they contribute surfaces only. A smooth triangle's shading normal is the
// barycentric blend of its vertex normals, turned to the side of the geometric normal.
#pragma once

#include <vector>

#include "renderer/accel/bvh.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// Ray-triangle test (Moller-Trumbore in double precision): t and barycentrics (b1, b2).
bool IntersectTriangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                       const glm::dvec3& p2, double tMin, double tMax, double* t, double* b1,
                       double* b2);

class TriangleShape : public Shape {
  public:
    TriangleShape(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);
    TriangleShape(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
                  const glm::dvec3& n0, const glm::dvec3& n1, const glm::dvec3& n2);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Inside(const glm::dvec3&) const override { return false; }
  private:
    glm::dvec3 p_[3], n_[3];
    bool smooth_;
};

class MeshShape : public Shape {
  public:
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
