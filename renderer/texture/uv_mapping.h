// Where a pigment is evaluated: the pattern-space point of a texture point.
//
// Design note. A pigment reads the world point through its patternFromWorld; with
// uv_mapping it reads the surface's (u, v) instead, as the point (u, v, 0) (POV-Ray's
// UV_MAPPING, the pigment's own transforms applied to it). Shapes without POV-Ray (u, v) give
// (0, 0) there, as POV-Ray's objects without UVCoord leave it.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"
#include "renderer/texture/pattern.h"

namespace nsc::texture {

/// The point `pigment`'s pattern is evaluated at for the texture point `at`.
glm::dvec3 PatternSpacePoint(const scene::Pigment& pigment, const TexturePoint& at);

}  // namespace nsc::texture
