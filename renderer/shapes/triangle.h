// Triangles and smooth triangles, and the ray-triangle test meshes share.
//
// Design note. Triangles have no inside (POV-Ray's triangle without inside_vector), so in CSG
// they contribute surfaces only. A smooth triangle's shading normal is the
// barycentric blend of its vertex normals, turned to the side of the geometric normal.
#pragma once

#include <memory>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// Ray-triangle test (Moller-Trumbore in double precision): t and barycentrics (b1, b2).
bool IntersectTriangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                       const glm::dvec3& p2, double tMin, double tMax, double* t, double* b1,
                       double* b2);

/// The barycentric blend of a smooth triangle's vertex normals n[0..2] at (b1, b2), turned to
/// the side of the unit geometric normal ng.
glm::dvec3 SmoothShadingNormal(const glm::dvec3& ng, const glm::dvec3* n, double b1, double b2);

class TriangleShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::Triangle& s);
    static std::unique_ptr<Shape> Create(const scene::SmoothTriangle& s);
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

}  // namespace nsc::shapes
