// material_map { }: an image whose colour picks one of a list of textures, as POV-Ray 3.7's
// material_map (imageutil.cpp) picks it.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::texture {

/// The index of the entry `map` picks at pattern-space `p` among `count` textures: the red of
/// the image there times 255, truncated; above `count` taken modulo `count`, equal to it the
/// last (POV-Ray walks its list of textures and stops at the end); 0 off the image (`once`)
/// or before the image is loaded. nsc reads images as colours, so a palette image gives its
/// colour's red, not its palette index.
std::size_t MaterialMapIndex(const scene::ImageMap& map, const glm::dvec3& p, std::size_t count);

/// The texture of `t` (a material map: t.materialMap set, t.textureMap its textures) at
/// pattern-space `p`.
const scene::Texture& MaterialMapEntry(const scene::Texture& t, const glm::dvec3& p);

}  // namespace nsc::texture
