// Textures: pigment, finish, texture and interior blocks, with POV-Ray's defaults.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// The block pattern (scene::kPigmentPatterns) whose keyword is next, or null.
const scene::PigmentPatternName* PeekBlockPattern(Evaluator& ev, BlockReader& r) {
    if (r.AtEnd() || !r.Peek().isKeyword) return nullptr;
    const std::string& word = ev.Name(r.Peek().sym);
    for (const scene::PigmentPatternName& pattern : scene::kPigmentPatterns)
        if (word == pattern.name) return &pattern;
    return nullptr;
}

// POV-Ray's pattern vocabulary: the patterns nsc does not draw yet (issue 18) and the words
// that modify a pattern. In a pigment or texture each is read with the values after it (a
// pattern's parameters and colours) and ignored with one warning per word.
// A table, kept dense.
// clang-format off
constexpr std::string_view kPatternWords[] = {
    // patterns
    "agate", "aoi", "average", "boxed", "bozo", "brick", "bumps", "cells", "crackle", "cubic",
    "cylindrical", "density_file", "dents", "facets", "gradient", "granite", "hexagon", "julia",
    "leopard", "magnet", "mandel", "marble", "onion", "pavement", "planar", "quilted", "radial",
    "ripples", "slope", "spherical", "spiral1", "spiral2", "spotted", "square", "tiling", "triangular",
    "waves", "wood", "wrinkles",
    // their modifiers
    "accuracy", "agate_turb", "altitude", "brick_size", "bump_size", "control0", "control1",
    "coords", "cubic_wave", "df3", "exponent", "exterior", "form", "frequency", "interior",
    "interpolate", "lambda", "magnet", "map_type", "max_iteration", "metric", "mortar",
    "no_bump_scale", "noise_generator", "number_of_sides", "number_of_tiles", "octaves", "offset",
    "omega", "once", "pattern", "phase", "poly_wave", "precision", "quaternion", "quick_color",
    "quick_colour", "ramp_wave", "scallop_wave", "sine_wave", "size", "slice", "solid",
    "triangle_wave", "turb_depth", "turbulence", "type", "use_alpha", "use_color", "use_colour",
    "use_index", "uv_mapping", "water_level",
};
// clang-format on

/// Skips a pattern word and the values after it (numbers, colours, file names, objects, and
/// values of kind `alsoKind`: the pigments or textures of `checker pigment {...} pigment {...}`),
/// warning once.
bool SkipPatternWord(Evaluator& ev, BlockReader& r, ValueKind alsoKind) {
    if (r.AtEnd() || !r.Peek().isKeyword) return false;
    const std::string& word = ev.Name(r.Peek().sym);
    if (std::find(std::begin(kPatternWords), std::end(kPatternWords), word) ==
        std::end(kPatternWords))
        return false;
    const SourceLoc at = r.Next().loc;
    ev.Unsupported(at, word,
                   "'" + word +
                       "' (a pattern or one of its modifiers) is not drawn "
                       "by nsc yet and is ignored");
    while (!r.AtEnd() && !r.Peek().isKeyword &&
           (r.Peek().value.IsNumeric() || r.Peek().value.kind == alsoKind ||
            r.Peek().value.kind == ValueKind::Object || r.Peek().value.kind == ValueKind::String))
        r.Next();
    return true;
}

}  // namespace

Value Evaluator::BuildPigment(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "pigment");
    scene::Pigment p = defaultTexture_.pigment;
    if (r.PeekValue(ValueKind::Pigment))
        p = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(*this, r, m)) {
            p.patternFromWorld = p.patternFromWorld * glm::inverse(m);
        } else if (const scene::PigmentPatternName* pattern = PeekBlockPattern(*this, r)) {
            r.Next();
            p.kind = pattern->kind;
            p.color1 = pattern->defaultColor1;
            p.color2 = pattern->defaultColor2;
            const std::string name = pattern->name;
            scene::Color* colors[] = {&p.color1, &p.color2};
            for (scene::Color* c : colors) {
                if (r.PeekNumeric()) {
                    *c = r.NextColor("a " + name + " colour");
                } else if (r.PeekValue(ValueKind::Pigment)) {
                    // `checker pigment {...} pigment {...}`: a pattern of pigments. A solid one
                    // gives its colour; a patterned one is drawn by its first colour.
                    const SourceLoc at = r.Peek().loc;
                    const auto& sub =
                        *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
                    if (sub.kind != scene::Pigment::Kind::Solid)
                        Unsupported(at, name + " of patterned pigments",
                                    "a patterned pigment inside '" + name +
                                        "' is drawn by its first colour");
                    *c = sub.color1;
                } else {
                    break;
                }
            }
        } else if (r.PeekNumeric()) {
            p.kind = scene::Pigment::Kind::Solid;
            p.color1 = r.NextColor("the pigment colour");
        } else if (r.PeekValue(ValueKind::Object)) {
            // The object pattern: `object { OBJECT pigment {...}, pigment {...} }`.
            Unsupported(r.Next().loc, "object pattern",
                        "the object pattern is not drawn by nsc yet and is ignored");
        } else if (SkipPatternWord(*this, r, ValueKind::Pigment)) {
            // A pattern pigment keeps its solid colour (black unless one is given); its
            // color_map is ignored. POV-Ray would show the pattern.
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Pigment;
    v.ref = std::make_shared<const scene::Pigment>(p);
    return v;
}

Value Evaluator::BuildFinish(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "finish");
    scene::Finish f = defaultTexture_.finish;
    if (r.PeekValue(ValueKind::Finish))
        f = *std::get<std::shared_ptr<const scene::Finish>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("ambient")) {
            f.ambient = r.NextColor("the ambient value");
        } else if (r.AcceptKeyword("diffuse")) {
            f.diffuse = r.NextShadingFloat("the diffuse value");
        } else if (r.AcceptKeyword("brilliance")) {
            f.brilliance = r.NextShadingFloat("the brilliance value");
        } else if (r.AcceptKeyword("specular")) {
            f.specular = r.NextShadingFloat("the specular value");
        } else if (r.AcceptKeyword("roughness")) {
            f.roughness = r.NextShadingFloat("the roughness value");
            if (f.roughness <= 0) Fail(r.Loc(), "finish: roughness must be > 0");
        } else if (r.AcceptKeyword("phong")) {
            f.phong = r.NextShadingFloat("the phong value");
        } else if (r.AcceptKeyword("phong_size")) {
            f.phongSize = r.NextShadingFloat("the phong_size value");
        } else if (r.AcceptKeyword("metallic")) {
            f.metallic = r.PeekNumeric() ? r.NextShadingFloat("the metallic value") : 1.0;
        } else if (r.AcceptKeyword("reflection")) {
            SourceLoc at = r.HereLoc();
            const Value& v = r.NextValue("the reflection value");
            if (v.kind == ValueKind::Array) {
                // reflection { [min,] max ... }: nsc uses the maximum (last colour given).
                const auto& list = v.Arr()->elems;
                if (list.empty()) Fail(at, "finish: reflection { } needs a value");
                f.reflection = ToColor(list.size() > 1 ? list[1] : list[0], at);
            } else {
                f.reflection = ToColor(v, at);
            }
        } else if (SkipIgnored(
                       *this, r,
                       {"conserve_energy", "crand", "irid", "albedo", "fresnel", "emission"})) {
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Finish;
    v.ref = std::make_shared<const scene::Finish>(f);
    return v;
}

Value Evaluator::BuildTexture(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "texture");
    scene::Texture t = defaultTexture_;  // POV-Ray starts every texture from the #default one
    if (r.PeekValue(ValueKind::Texture))
        t = *std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(*this, r, m)) {
            TransformTexture(t, m);
        } else if (r.PeekValue(ValueKind::Pigment)) {
            t.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
        } else if (r.PeekValue(ValueKind::Finish)) {
            t.finish = *std::get<std::shared_ptr<const scene::Finish>>(r.Next().value.ref);
        } else if (r.PeekKeyword("checker")) {
            // texture { checker texture {...} texture {...} }: a pattern of textures.
            const SourceLoc at = r.Next().loc;
            Unsupported(at, "checker of textures",
                        "'checker' of textures is not drawn by nsc yet: the texture is used "
                        "without it");
            while (!r.AtEnd() && !r.Peek().isKeyword && r.Peek().value.kind == ValueKind::Texture)
                r.Next();
        } else if (r.PeekValue(ValueKind::Object)) {
            Unsupported(r.Next().loc, "object pattern",
                        "the object pattern is not drawn by nsc yet and is ignored");
        } else if (SkipPatternWord(*this, r, ValueKind::Texture)) {
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Texture;
    v.ref = std::make_shared<const scene::Texture>(t);
    return v;
}

Value Evaluator::BuildInterior(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "interior");
    scene::Interior in;
    if (r.PeekValue(ValueKind::Interior))
        in = *std::get<std::shared_ptr<const scene::Interior>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("ior")) {
            in.ior = r.NextShadingFloat("the ior value");
        } else if (SkipIgnored(*this, r,
                               {"caustics", "dispersion", "fade_distance", "fade_power",
                                "fade_color", "fade_colour"})) {
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Interior;
    v.ref = std::make_shared<const scene::Interior>(in);
    return v;
}

void Evaluator::RunDefault(const Item& item) {
    std::vector<Elem> elems;
    Expand(item.body, &elems);
    BlockReader r(*this, elems, item.loc, "#default");
    while (!r.AtEnd()) {
        const Elem& el = r.Peek();
        if (el.isKeyword) r.Unexpected();
        const Value& v = el.value;
        if (v.kind == ValueKind::Texture)
            defaultTexture_ = *std::get<std::shared_ptr<const scene::Texture>>(v.ref);
        else if (v.kind == ValueKind::Pigment)
            defaultTexture_.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
        else if (v.kind == ValueKind::Finish)
            defaultTexture_.finish = *std::get<std::shared_ptr<const scene::Finish>>(v.ref);
        else if (v.kind != ValueKind::None)  // None: an ignored block (normal { }), warned
            r.Unexpected();
        r.Next();
    }
}

}  // namespace nsc::lang
