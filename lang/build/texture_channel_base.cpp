// A pigment, normal or finish block inside a texture or an object starts from the
// texture's own.
//
// POV-Ray parses `texture { T pigment { quick_color red 1 } }` and `texture { T finish
// { phong 1 } }` over the pigment and finish the texture holds at that point (T's, or the
// #default texture's), so a block of modifiers changes them instead of replacing them with
// a fresh default: chess2.pov's pieces keep T_Silver_3B under a quick_color, and a finish
// block adds phong to T's reflection (measured with povray). A block that names its own
// pigment, colour, pattern or finish starts from that, as before. On an object the texture is
// its own so far: `object { O finish { phong 1 } }` keeps O's reflection.
#include <string_view>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// Words that modify a pigment or normal without choosing what it is.
bool IsModifierWord(std::string_view word) {
    static constexpr std::string_view kWords[] = {
        "scale",      "rotate",       "translate",    "matrix",    "transform",
        "turbulence", "octaves",      "omega",        "lambda",    "frequency",
        "phase",      "quick_color",  "quick_colour", "ramp_wave", "triangle_wave",
        "sine_wave",  "scallop_wave", "cubic_wave",   "poly_wave", "noise_generator",
    };
    for (std::string_view w : kWords)
        if (w == word) return true;
    return false;
}

// The texture's pigment, finish and normal after the elements read so far: the texture it
// starts from (a texture block's first texture, the copied object's texture, or the #default
// texture), then each texture, pigment, finish or normal given, and each transform, which
// moves what is there already (POV-Ray transforms a texture as it reads the transform).
scene::Texture CurrentTexture(Evaluator& ev, const Evaluator::ChannelParent& parent,
                              scene::Texture current) {
    std::vector<Elem> elems = *parent.elems;  // a reader's own copy: reading moves through it
    BlockReader r(ev, elems, SourceLoc{}, "texture", /*keepFunctions=*/true);
    bool textured = parent.isTexture;  // a texture block's transforms move its #default start
    if (parent.copiesObject && r.PeekValue(ValueKind::Object)) {
        const auto& node = std::get<std::shared_ptr<const ObjNode>>(r.Next().value.ref);
        if (node && (node->textured || node->inheritsTexture)) {
            current = node->obj.texture;
            textured = true;
        }
    }
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(ev, r, m)) {
            if (textured) TransformTexture(current, m);
            continue;
        }
        const Elem& e = r.Next();
        if (e.isKeyword) continue;
        const Value& v = e.value;
        if (v.kind == ValueKind::Texture) {
            current = *std::get<std::shared_ptr<const scene::Texture>>(v.ref);
        } else if (v.kind == ValueKind::Pigment) {
            current.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
        } else if (v.kind == ValueKind::Finish) {
            current.finish = *std::get<std::shared_ptr<const scene::Finish>>(v.ref);
        } else if (v.kind == ValueKind::Normal) {
            if (const auto& n = std::get<std::shared_ptr<const scene::Normal>>(v.ref))
                current.normal = *n;
        } else {
            continue;
        }
        textured = true;
    }
    return current;
}

}  // namespace

void Evaluator::StartFromTextureChannel(BlockClass c, const ChannelParent& parent,
                                        std::vector<Elem>& elems, SourceLoc at) {
    // Only modifiers first: a block that begins with what it is starts from that.
    bool modifiersFirst = elems.empty();
    if (!elems.empty()) {
        const Elem& first = elems.front();
        const ValueKind k = first.value.kind;
        modifiersFirst = first.isKeyword ? IsModifierWord(Name(first.sym))
                                         : k == ValueKind::Transform || k == ValueKind::ColorMap ||
                                               k == ValueKind::PigmentMap || k == ValueKind::Warp;
    }
    const bool namesFinish =
        !elems.empty() && !elems.front().isKeyword && elems.front().value.kind == ValueKind::Finish;
    if (c == BlockClass::Finish ? namesFinish : !modifiersFirst) return;

    const scene::Texture current = CurrentTexture(*this, parent, defaultTexture_);
    if (!current.textureMap.empty()) return;  // a pattern of textures has no channel of its own
    Elem base;
    base.loc = at;
    if (c == BlockClass::Pigment) {
        base.value.kind = ValueKind::Pigment;
        base.value.ref = std::make_shared<const scene::Pigment>(current.pigment);
    } else if (c == BlockClass::Finish) {
        base.value.kind = ValueKind::Finish;
        base.value.ref = std::make_shared<const scene::Finish>(current.finish);
    } else if (c == BlockClass::Normal && current.normal) {
        base.value.kind = ValueKind::Normal;
        base.value.ref = std::make_shared<const scene::Normal>(*current.normal);
    } else {
        return;
    }
    elems.insert(elems.begin(), std::move(base));
}

}  // namespace nsc::lang
