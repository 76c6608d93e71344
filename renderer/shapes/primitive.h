// Primitives: anything a ray can hit, with world bounds, nearest-hit and inside tests.
//
// Design note. The renderer sees every scene object through this one interface: the top-level
// BVH stores Primitives, CSG combines them, NURBS patches are Primitives that delegate to a
// NURBS method. Intersect returns the nearest hit with t in (tMin, tMax); IntersectAll lists
// every crossing (CSG needs them to apply POV-Ray's inside/outside rules); Inside answers for
// world points (CSG and `inverse`). Geometric normals in a hit point out of the solid (so
// refraction can tell entering from leaving); shading turns them toward the viewer.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/math/ray.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/scene/description.h"

namespace nsc::shapes {

using math::Bounds3;
using math::Ray;

/// \brief What shading needs from an object: its texture and interior, and shadow casting.
struct Material {
    scene::Texture texture{};
    /// interior_texture: seen where the ray runs along the raw normal (null: `texture`).
    std::shared_ptr<const scene::Texture> interiorTexture;
    scene::Interior interior{};
    bool noShadow = false;
    bool hollow = false;            ///< fog fills it (scene::Object::hollow)
    bool doubleIlluminate = false;  ///< lit from both sides (scene::Object::doubleIlluminate)
    bool uvMapping = false;  ///< textures read the surface's (u, v, 0) (scene::Object::uvMapping)
};

class Primitive;

/// \brief One ray-surface crossing in world space.
struct SurfaceHit {
    double t = math::kInfinity;
    glm::dvec3 p{0.0};
    glm::dvec3 ng{0.0, 0.0, 1.0};  ///< unit geometric normal, out of the solid
    glm::dvec3 ns{0.0, 0.0, 1.0};  ///< unit shading normal (interpolated, same side as ng)
    glm::dvec2 uv{0.0};
    int objectIndex = -1;  ///< top-level object index
    const Material* material = nullptr;
    /// A face mixing its corners' textures (null: none): whole textures, each shaded and then
    /// weighted (POV-Ray's mesh Determine_Textures); `material` is the first corner's.
    const Material* cornerMaterial[3] = {nullptr, nullptr, nullptr};
    glm::vec3 cornerWeight{0.0f};
    const Primitive* primitive = nullptr;  ///< the leaf primitive hit (not the CSG around it)
    int iterations = 0;
    render::MethodId method = render::MethodId::None;
    /// How far the reported point may be from the true surface (world units); secondary rays
    /// start at least this far off it. Zero for closed-form intersectors, whose error is
    /// rounding only; NURBS methods converge to a tolerance.
    double errorBound = 0.0;
};

/// What a ray is, for the objects some rays do not see (POV-Ray's ray flags): image rays are
/// camera rays and the refractions after them (no_image hides objects from them), reflected
/// rays every ray after a reflection (no_reflection), and Other the rest (shadow rays).
enum class RayKind : std::uint8_t { Image, Reflected, Other };

/// \brief What a secondary ray knows and asks beyond its segment.
struct RayQuery {
    /// The leaf primitive the ray leaves and its surface parameters there (null: none). A
    /// NURBS method uses it to skip the root the ray starts on (see
    /// NurbsMethod::IntersectSecondary).
    const Primitive* start = nullptr;
    glm::dvec2 startUv{0.0};
    /// Any crossing in (tMin, tMax) is an answer (shadow rays), not only the nearest.
    bool anyHit = false;
    RayKind kind = RayKind::Image;
};

class Primitive {
  public:
    virtual ~Primitive() = default;
    /// World bounds; infinite in some axis for unbounded primitives (planes).
    virtual Bounds3 WorldBounds() const = 0;
    bool Bounded() const { return WorldBounds().Finite(); }
    /// Bounds of the region Inside() accepts (infinite for planes and inverses); CSG
    /// intersections and differences clip their bounds with it.
    virtual Bounds3 SolidBounds() const { return WorldBounds(); }
    /// Nearest crossing with t in (tMin, tMax); fills *hit completely.
    virtual bool Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const = 0;
    /// Intersect for a secondary ray: with query.anyHit any crossing in (tMin, tMax) may be
    /// returned. Primitives that cannot use the query answer Intersect.
    virtual bool IntersectQuery(const Ray& ray, double tMin, double tMax, const RayQuery& query,
                                SurfaceHit* hit) const {
        (void)query;
        return Intersect(ray, tMin, tMax, hit);
    }
    /// Every crossing with t in (tMin, tMax), appended in any order.
    virtual void IntersectAll(const Ray& ray, double tMin, double tMax,
                              std::vector<SurfaceHit>& hits) const = 0;
    /// Whether a world point is inside the solid (false for surfaces without inside).
    virtual bool Inside(const glm::dvec3& worldPoint) const = 0;
    /// Inside the object turned inside out as POV-Ray inverts it (a difference's subtracted
    /// parts): each shape inverted, its clips not, so a clipped object's complement lies
    /// within its clips. Without clips, the points not Inside.
    virtual bool InsideComplement(const glm::dvec3& worldPoint) const {
        return !Inside(worldPoint);
    }
    /// True for NURBS primitives (the camera method may serve them outside the BVH).
    virtual bool IsNurbs() const { return false; }
};

}  // namespace nsc::shapes
