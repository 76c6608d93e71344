// The texture tree: layers and patterns of textures, walked as POV-Ray 3.7's Trace walks them.
//
// Design note. A scene::Texture is a plain layer (pigment, finish, the layers below it) or a
// pattern of textures (texture_map, a block pattern of textures, average) whose entries are
// textures again. Shading and shadow rays walk the same tree: a pattern picks its entries here
// (TextureMapEntries), each entry is shaded whole (its own layers, reflection and
// transmission) and the results are mixed by the weights, as POV-Ray's
// ComputeOneTextureColour does; a plain texture's layers are composed top to bottom by the
// integrator (Integrator::ShadeLayers). Shadow rays are filtered by every layer's
// filter * colour + transmit (ShadowFilter, POV-Ray's ComputeShadowTexture).
#pragma once

#include <vector>

#include "renderer/render/shading.h"
#include "renderer/scene/description.h"
#include "renderer/texture/pattern.h"

namespace nsc::render {

/// \brief One entry of a pattern of textures at a point, and its share of the result.
struct WeightedTexture {
    const scene::Texture* texture = nullptr;
    double weight = 1.0;
};

/// The entries of the pattern of textures `t` (t.textureMap not empty) that colour the point
/// `at`, with their weights (one or two for a pattern, all for average); *entryPoint is the
/// point the entries are evaluated at (the pattern-space point, after turbulence).
std::vector<WeightedTexture> TextureMapEntries(const scene::Texture& t,
                                               const texture::TexturePoint& at,
                                               texture::TexturePoint* entryPoint);

/// \brief An interior's fake caustics as a shadow ray meets them: each layer of the texture
/// scales the light it lets through by 1 + |n . d|^power, n the surface's normal turned against
/// the shadow ray and tilted by that layer's own normal (POV-Ray's ComputeShadowColour and
/// ComputeShadowTexture), d the shadow ray's direction.
struct ShadowCaustics {
    double power = 0.0;                ///< scene::Interior::caustics; 0: none
    glm::dvec3 normal{0.0, 1.0, 0.0};  ///< unit, against the shadow ray
};

/// What a shadow ray crossing `t` at `at` keeps of the light: the product of each layer's
/// filter * colour + transmit (and fake caustics); a pattern of textures mixes its entries' by
/// the weights.
Rgb ShadowFilter(const scene::Texture& t, const texture::TexturePoint& at,
                 const ShadowCaustics& caustics = {});

}  // namespace nsc::render
