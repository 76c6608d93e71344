// Normals: how `normal { }` tilts the shading normal, as POV-Ray 3.7's Perturb_Normal does.
//
// Design note. One table (normal.cpp) maps each scene::Normal::Kind to its perturbation
// (renderer/texture/normals/, one file each): POV-Ray's special normals (bumps, dents, ripples,
// waves, wrinkles, quilted) and the generic one every other pattern takes, the gradient of the
// pattern's value. Around them normal.cpp does what they share: the point and the normal taken
// to pattern space (the normal by the transpose of the transform, normalised unless
// no_bump_scale: with it the tilt shrinks as the texture grows) and back, and normal_map's
// blend of its entries' normals.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"
#include "renderer/texture/pattern.h"

namespace nsc::texture {

/// The shading normal `n` (world space, unit, facing the viewer) tilted by `normal` at `at`:
/// unit length, finite (the untilted `n` where a tilt would cancel it). Pure and thread-safe.
glm::dvec3 PerturbNormal(const scene::Normal& normal, const TexturePoint& at, glm::dvec3 n);

}  // namespace nsc::texture
