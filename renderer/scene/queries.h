// What a scene asks of its own geometry and textures while it is being read: POV-Ray's
// trace(), inside(), min_extent() and max_extent(), and the colour of a pigment function
// (`function { pigment { ... } }`, as functions.inc's eval_pigment() calls it).
//
// Design note. The language cannot answer these itself (it has no intersection code), and it
// must not depend on the renderer. So the question crosses back as the plain description: the
// language hands an Object over once (Add), and asks by handle; the renderer implements the
// interface (renderer/render/scene_queries.cpp) and the command joins the two. An object is
// added once however often it is asked about, so a loop that traces the same terrain a
// thousand times builds its geometry once.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "renderer/scene/description.h"

namespace nsc::scene {

class SceneQueries {
  public:
    using Handle = std::uint32_t;
    struct TraceHit {
        bool hit = false;
        glm::dvec3 point{0.0};   ///< POV-Ray's answer for a miss: <0, 0, 0>
        glm::dvec3 normal{0.0};  ///< unit, facing the ray's origin side; <0, 0, 0> for a miss
    };

    virtual ~SceneQueries() = default;
    /// Makes `object` (in world space, CSG children included) answerable.
    virtual Handle Add(const Object& object) = 0;
    /// The first crossing of the ray from `origin` along `direction` (any length).
    virtual TraceHit Trace(Handle object, const glm::dvec3& origin,
                           const glm::dvec3& direction) = 0;
    virtual bool Inside(Handle object, const glm::dvec3& point) = 0;
    /// The object's world bounding box as POV-Ray computes it (±1e10 where it is unbounded).
    virtual void Extent(Handle object, glm::dvec3* lo, glm::dvec3* hi) = 0;
    /// The pigment's colour at a world point, as the renderer shades it. The language fills a
    /// pattern's noise_generator 0 with global_settings' before asking.
    virtual Color EvalPigment(const Pigment& pigment, const glm::dvec3& point) = 0;
};

}  // namespace nsc::scene
