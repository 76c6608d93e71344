// Object-space geometry and the primitive that places it in the world.
//
// Design note. A Shape knows only its own object space: bounds, every crossing of a ray, and
// inside-ness. TransformedPrimitive moves the ray into object space (the parameter t is
// unchanged because directions are not renormalised), and moves hit points and normals back
// (normals by the inverse transpose). Root finding stays apart from building the hit record.
#pragma once

#include <memory>
#include <string>

#include <glm/mat3x3.hpp>

#include "renderer/math/transform.h"
#include "renderer/shapes/primitive.h"

namespace nsc::shapes {

/// \brief A crossing in object space: normal not necessarily unit, pointing out of the solid.
struct LocalHit {
    double t = 0;
    glm::dvec3 n{0, 0, 1};
    glm::dvec3 ns{0, 0, 0};  ///< shading normal, or zero to use n
    glm::dvec2 uv{0};
    /// The shape's own texture at the hit (a mesh face's), an index into the primitive's part
    /// materials; -1: the object's.
    int part = -1;
    /// A face whose corners have textures of their own: their parts (-1: none) and the
    /// point's weights of the corners, by which the textures are mixed.
    int cornerPart[3] = {-1, -1, -1};
    glm::vec3 cornerWeight{0.0f};
};

/// Appends a crossing to a Hits() output when there is room (the shapes' common step).
inline void PushHit(LocalHit* out, int& n, int maxHits, double t, const glm::dvec3& normal,
                    const glm::dvec2& uv = glm::dvec2(0.0)) {
    if (n < maxHits) out[n++] = LocalHit{t, normal, glm::dvec3(0.0), uv};
}

class Shape {
  public:
    static constexpr int kMaxHits = 8;
    virtual ~Shape() = default;
    virtual Bounds3 ObjectBounds() const = 0;
    /// Up to maxHits crossings with t in (tMin, tMax), any order; returns their count.
    virtual int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                     int maxHits) const = 0;
    /// Nearest crossing; the default picks it from Hits.
    virtual bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const;
    virtual bool Inside(const glm::dvec3& p) const = 0;
    /// Told once, before any ray, how the shape's normals reach world space (the inverse
    /// transpose of its transform's linear part). A shape whose shading normals POV-Ray blends
    /// in world space (height_field's smooth normals) weighs them by it; others ignore it.
    virtual void SetWorldNormalMatrix(const glm::dmat3& /*worldFromObjectNormals*/) {}
    /// What the shape learnt while rendering that the user should know (an isosurface's
    /// gradient against its max_gradient); empty for most.
    virtual std::string AfterRenderWarning() const { return {}; }
};

/// \brief A Shape with its transform, material and the object it belongs to.
class TransformedPrimitive : public Primitive {
  public:
    TransformedPrimitive(std::unique_ptr<Shape> shape, const math::Transform& worldFromObject,
                         const Material* material, int objectIndex, bool inverse);

    Bounds3 WorldBounds() const override { return worldBounds_; }
    Bounds3 SolidBounds() const override;
    bool Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const override;
    void IntersectAll(const Ray& ray, double tMin, double tMax,
                      std::vector<SurfaceHit>& hits) const override;
    bool Inside(const glm::dvec3& worldPoint) const override;
    const Shape& GetShape() const { return *shape_; }
    const math::Transform& WorldFromObject() const { return worldFromObject_; }
    /// The materials of the shape's own textures (LocalHit::part), owned by the scene.
    void SetPartMaterials(std::vector<const Material*> parts) { partMaterials_ = std::move(parts); }

  private:
    SurfaceHit ToWorld(const Ray& worldRay, const LocalHit& local) const;

    std::unique_ptr<Shape> shape_;
    math::Transform worldFromObject_;
    Bounds3 worldBounds_;
    const Material* material_;
    std::vector<const Material*> partMaterials_;
    int objectIndex_;
    bool inverse_;
};

}  // namespace nsc::shapes
