#include "renderer/render/texture_tree.h"

#include <span>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "renderer/render/finish.h"
#include "renderer/texture/blend_map.h"
#include "renderer/texture/material_map.h"
#include "renderer/texture/normal.h"
#include "renderer/texture/pattern_value.h"

namespace nsc::render {

std::vector<WeightedTexture> TextureMapEntries(const scene::Texture& t,
                                               const texture::TexturePoint& at,
                                               texture::TexturePoint* entryPoint) {
    const std::span<const scene::TextureMapEntry> map(t.textureMap);
    const glm::dvec3 p = glm::dvec3(t.patternFromWorld * glm::dvec4(at.world, 1.0));
    *entryPoint = at;
    entryPoint->world = texture::PatternSpacePoint(t.pattern, p);
    std::vector<WeightedTexture> out;
    if (t.average) {
        // ComputeAverageTextureColours: each entry weighted by its value over their sum.
        double total = 0.0;
        for (const scene::TextureMapEntry& e : map) total += static_cast<float>(e.value);
        if (total == 0.0) return out;
        for (const scene::TextureMapEntry& e : map)
            out.push_back({e.texture.get(), static_cast<float>(e.value) / total});
        return out;
    }
    if (t.materialMap) {
        out.push_back({&texture::MaterialMapEntry(t, p), 1.0});
        return out;
    }
    const double value = texture::PatternValueAt(t.pattern, p, at);
    const texture::BlendPick pick = texture::SearchBlendMap(map, value);
    out.push_back({map[pick.cur].texture.get(), pick.curWeight});
    if (pick.prev != pick.cur) out.push_back({map[pick.prev].texture.get(), pick.prevWeight});
    return out;
}

namespace {

// One layer's share of a shadow ray's light: its pigment's transmitted colour, times the fake
// caustics its normal makes.
Rgb LayerShadowFilter(const scene::Texture& layer, const texture::TexturePoint& at,
                      const ShadowCaustics& caustics) {
    Rgb filter = TransmittedColor(texture::EvaluatePigment(layer.pigment, at));
    if (caustics.power != 0.0) {
        const glm::dvec3 n = layer.normal
                                 ? texture::PerturbNormal(*layer.normal, at, caustics.normal)
                                 : caustics.normal;
        filter *= CausticsFactor(caustics.power, glm::dot(n, at.rayDirection));
    }
    return filter;
}

}  // namespace

Rgb ShadowFilter(const scene::Texture& t, const texture::TexturePoint& at,
                 const ShadowCaustics& caustics) {
    if (!t.textureMap.empty()) {
        texture::TexturePoint entryPoint;
        Rgb mixed(0.0);
        for (const WeightedTexture& w : TextureMapEntries(t, at, &entryPoint))
            mixed += w.weight * ShadowFilter(*w.texture, entryPoint, caustics);
        return mixed;
    }
    Rgb filter = LayerShadowFilter(t, at, caustics);
    for (const scene::Texture& layer : t.layersBelow)
        filter *= LayerShadowFilter(layer, at, caustics);
    return filter;
}

}  // namespace nsc::render
