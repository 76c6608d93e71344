// pigment_map and texture_map: maps whose entries are pigments or textures, as POV-Ray's
// Parse_Blend_Map reads them (entries kept in the order given, neither sorted nor checked).
#include <cmath>
#include <limits>
#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

const char* MapName(bool isTexture) {
    return isTexture ? "texture_map" : "pigment_map";
}

}  // namespace

// `[value BODY]`: the value, then a pigment's or a texture's body (`[0.3 Jade]`,
// `[0.5 wood scale 0.2]`, `[0 pigment {P} finish {F}]` in a texture_map). The value may be left
// out in an average map only (its weight is then 1); which map it is is known when a pigment or
// texture takes it (CheckMapValues), so a missing value is kept as NaN until then.
Value Evaluator::BuildMapEntry(std::vector<Elem>& elems, SourceLoc loc, bool isTexture) {
    const bool hasValue =
        !elems.empty() && !elems[0].isKeyword && elems[0].value.kind == ValueKind::Float;
    std::vector<Elem> body(std::make_move_iterator(elems.begin() + (hasValue ? 1 : 0)),
                           std::make_move_iterator(elems.end()));
    auto arr = std::make_shared<ArrayValue>();
    arr->isList = true;
    arr->elems.push_back(hasValue ? elems[0].value
                                  : Value::Float(std::numeric_limits<double>::quiet_NaN()));
    arr->elems.push_back(isTexture ? BuildTexture(body, loc) : BuildPigment(body, loc));
    arr->dims.push_back(2);
    Value v;
    v.kind = ValueKind::Array;
    v.ref = std::move(arr);
    return v;
}

Value Evaluator::BuildBlendMap(std::vector<Elem>& elems, SourceLoc loc, bool isTexture) {
    const std::string map = MapName(isTexture);
    BlockReader r(*this, elems, loc, map.c_str());
    const ValueKind kind = isTexture ? ValueKind::TextureMap : ValueKind::PigmentMap;
    std::vector<scene::PigmentMapEntry> pigments;
    std::vector<scene::TextureMapEntry> textures;
    if (r.PeekValue(kind)) {
        const Value& v = r.Next().value;
        if (isTexture)
            textures = *std::get<std::shared_ptr<const std::vector<scene::TextureMapEntry>>>(v.ref);
        else
            pigments = *std::get<std::shared_ptr<const std::vector<scene::PigmentMapEntry>>>(v.ref);
        if (!r.AtEnd()) r.Unexpected();
    }
    while (!r.AtEnd()) {
        if (!r.PeekValue(ValueKind::Array)) r.Unexpected();
        const Elem& el = r.Next();
        const std::vector<Value>& items = el.value.Arr()->elems;
        if (items.size() != 2 || items[0].kind != ValueKind::Float)
            Fail(el.loc, map + ": an entry is [value BODY]");
        const double value = items[0].num[0];
        if (isTexture)
            textures.push_back(
                {value, std::get<std::shared_ptr<const scene::Texture>>(items[1].ref)});
        else
            pigments.push_back(
                {value, std::get<std::shared_ptr<const scene::Pigment>>(items[1].ref)});
        if (pigments.size() + textures.size() > scene::kMaxColorMapEntries)
            Fail(el.loc, map + ": more than " + std::to_string(scene::kMaxColorMapEntries) +
                             " entries (POV-Ray: \"Too many entries in map. The maximum is " +
                             std::to_string(scene::kMaxColorMapEntries) + "\")");
    }
    if (pigments.empty() && textures.empty())
        Fail(loc, map + ": no entries (POV-Ray: \"Must have at least one entry in map.\")");
    Value v;
    v.kind = kind;
    if (isTexture)
        v.ref = std::make_shared<const std::vector<scene::TextureMapEntry>>(std::move(textures));
    else
        v.ref = std::make_shared<const std::vector<scene::PigmentMapEntry>>(std::move(pigments));
    return v;
}

template <class Entry>
void CheckMapValues(Evaluator& ev, std::vector<Entry>& map, bool average, SourceLoc at,
                    bool isTexture) {
    for (Entry& e : map) {
        if (!std::isnan(e.value)) continue;
        if (!average)
            ev.Fail(at, std::string(MapName(isTexture)) + ": an entry starts with its value, " +
                            "a float: [value " + (isTexture ? "TEXTURE" : "PIGMENT") +
                            "_BODY] (POV-Ray: \"Expected 'numeric expression'\"); only an " +
                            "average map may leave it out");
        e.value = 1.0;
    }
}

void CheckMapValues(Evaluator& ev, scene::Pigment& p, SourceLoc at) {
    CheckMapValues(ev, p.pigmentMap, p.average, at, false);
}

void CheckMapValues(Evaluator& ev, scene::Texture& t, SourceLoc at) {
    CheckMapValues(ev, t.textureMap, t.average, at, true);
}

// A warp of a pattern of textures acts on its pattern's point, where its entries are read too
// (POV-Ray's ComputeOneTextureColour warps the point, then hands it on). Only a texture block
// that gives the pattern takes one: a plain texture's warp goes in its pigment or normal, and a
// declared pattern of textures named in the block takes transforms only.
void ReadTextureWarp(Evaluator& ev, BlockReader& r, scene::Texture& t, bool patternHere) {
    if (!patternHere)
        ev.Fail(r.Peek().loc,
                "texture: a warp belongs to a pattern of textures given in the same block "
                "(texture_map, a block pattern of textures, average); a plain texture's warp "
                "goes in its pigment or normal (POV-Ray: \"No matching } in 'texture', warp "
                "found instead\")");
    ReadWarp(r, t.pattern, t.patternFromWorld);
}

// POV-Ray's Link_Textures refuses a pattern of textures on either side of a layer.
void LayerTexture(Evaluator& ev, SourceLoc at, scene::Texture& stack, const scene::Texture& top) {
    if (!stack.textureMap.empty())
        ev.Fail(at,
                "texture: a layer over a pattern of textures (texture_map or a block pattern "
                "of textures) (POV-Ray: \"Cannot layer over a patterned texture.\")");
    if (!top.textureMap.empty())
        ev.Fail(at,
                "texture: a pattern of textures (texture_map or a block pattern of textures) "
                "layered over another texture (POV-Ray: \"Cannot layer a patterned texture "
                "over another.\")");
    scene::Texture below = std::move(stack);
    std::vector<scene::Texture> under = std::move(below.layersBelow);
    below.layersBelow.clear();
    stack = top;
    stack.layersBelow.push_back(std::move(below));
    for (scene::Texture& layer : under) stack.layersBelow.push_back(std::move(layer));
}

Value Evaluator::BuildMaterial(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "material");
    MaterialValue m;
    if (r.PeekValue(ValueKind::Material))
        m = *std::get<std::shared_ptr<const MaterialValue>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        glm::dmat4 t;
        const SourceLoc at = r.HereLoc();
        if (ReadTransform(*this, r, t)) {
            // A material's transform moves its textures (the interior has nothing to move).
            for (std::shared_ptr<const scene::Texture>* tex : {&m.texture, &m.interiorTexture}) {
                if (!*tex) continue;
                scene::Texture moved = **tex;
                TransformTexture(moved, t);
                *tex = std::make_shared<const scene::Texture>(std::move(moved));
            }
        } else if (r.PeekValue(ValueKind::Texture)) {
            const auto& tex = std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
            if (m.texture) {
                scene::Texture layered = *m.texture;
                LayerTexture(*this, at, layered, *tex);
                m.texture = std::make_shared<const scene::Texture>(std::move(layered));
            } else {
                m.texture = tex;
            }
        } else if (r.PeekValue(ValueKind::InteriorTexture)) {
            m.interiorTexture = std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
        } else if (r.PeekValue(ValueKind::Interior)) {
            m.interior = std::get<std::shared_ptr<const scene::Interior>>(r.Next().value.ref);
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Material;
    v.ref = std::make_shared<const MaterialValue>(std::move(m));
    return v;
}

}  // namespace nsc::lang
