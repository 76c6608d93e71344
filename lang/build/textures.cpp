// Textures: pigment, finish, texture and interior blocks, with POV-Ray's defaults.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <span>
#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// POV-Ray's pattern vocabulary: the patterns and their modifiers. A pigment reads the patterns
// of scene::kPatternNames and their modifiers (ReadPatternPart) before it gets here; the rest
// (crackle, ..., and every pattern of a texture, whose texture_map nsc does not draw) is read
// with the values after it (a pattern's parameters and colours) and ignored with one warning
// per word.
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
    using PatternKind = scene::Pattern::Kind;
    BlockReader r(*this, elems, loc, "pigment", /*keepFunctions=*/true);
    scene::Pigment p = defaultTexture_.pigment;
    if (r.PeekValue(ValueKind::Pigment))
        p = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
    // A checker that a modifier or a colour map changes is drawn as the pattern it is.
    auto checkerAsPattern = [&p] {
        if (p.kind != scene::Pigment::Kind::Checker) return;
        p.kind = scene::Pigment::Kind::Pattern;
        p.colorMap = {{0.0, p.color1}, {1.0, p.color2}};
    };
    // A block pattern's colours: `checker c1 c2`, `hexagon c1 c2 c3`, `brick c1 c2`, each a
    // colour or a pigment; the ones not given keep POV-Ray's default colours.
    std::vector<scene::Color> blockColors;
    auto readBlockColors = [&](PatternKind kind) {
        std::string name;
        for (const scene::PatternName& n : scene::kPatternNames)
            if (n.kind == kind) name = n.name;
        const std::span<const scene::ColorMapEntry> defaults = scene::DefaultColorMap(kind);
        blockColors.clear();
        for (const scene::ColorMapEntry& e : defaults) blockColors.push_back(e.color);
        for (scene::Color& c : blockColors) {
            if (r.PeekNumeric()) {
                c = r.NextColor("a " + name + " colour");
            } else if (r.PeekValue(ValueKind::Pigment)) {
                // `checker pigment {...} pigment {...}`: a pattern of pigments. A solid one
                // gives its colour; a patterned one is drawn by its first colour.
                const SourceLoc at = r.Peek().loc;
                const auto& sub =
                    *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
                if (sub.kind != scene::Pigment::Kind::Solid)
                    Unsupported(
                        at, name + " of patterned pigments",
                        "a patterned pigment inside '" + name + "' is drawn by its first colour");
                c = sub.kind == scene::Pigment::Kind::Pattern && !sub.colorMap.empty()
                        ? sub.colorMap.front().color
                        : sub.color1;
            } else {
                break;
            }
        }
    };
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(*this, r, m)) {
            p.patternFromWorld = p.patternFromWorld * glm::inverse(m);
        } else if (PeekPatternName(*this, r)) {
            blockColors.clear();
            ReadPatternPart(*this, r, p.pattern, readBlockColors);
            if (p.pattern.kind == PatternKind::Checker) {
                p.kind = scene::Pigment::Kind::Checker;
                p.color1 = blockColors[0];
                p.color2 = blockColors[1];
            } else {
                p.kind = scene::Pigment::Kind::Pattern;
                if (IsBlockPattern(p.pattern.kind)) {
                    p.colorMap.clear();
                    for (std::size_t i = 0; i < blockColors.size(); ++i)
                        p.colorMap.push_back({static_cast<double>(i), blockColors[i]});
                }
            }
        } else if (ReadFunctionPattern(*this, r, p.pattern)) {
            p.kind = scene::Pigment::Kind::Pattern;
        } else if (r.PeekValue(ValueKind::Warp)) {
            checkerAsPattern();
            ReadWarp(r, p.pattern, p.patternFromWorld);
        } else if (r.PeekValue(ValueKind::ColorMap)) {
            checkerAsPattern();
            p.colorMap = *std::get<std::shared_ptr<const std::vector<scene::ColorMapEntry>>>(
                r.Next().value.ref);
        } else if (ReadPatternPart(*this, r, p.pattern, nullptr)) {
            checkerAsPattern();
        } else if (r.PeekNumeric()) {
            p.kind = scene::Pigment::Kind::Solid;
            p.color1 = r.NextColor("the pigment colour");
        } else if (r.PeekValue(ValueKind::Object)) {
            // The object pattern: `object { OBJECT pigment {...}, pigment {...} }`.
            Unsupported(r.Next().loc, "object pattern",
                        "the object pattern is not drawn by nsc yet and is ignored");
        } else if (SkipPatternWord(*this, r, ValueKind::Pigment)) {
            // A pattern nsc lacks (crackle, ...): the pigment keeps what it had.
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Pigment;
    v.ref = std::make_shared<const scene::Pigment>(p);
    return v;
}

// color_map { [value colour] ... }, as POV-Ray's Parse_Colour_Map reads it: the entries kept in
// the order given (neither sorted nor checked: a value out of order or outside [0, 1] is used
// as it is), the old form [value1 value2 colour1 colour2] as two entries, a declared map alone.
Value Evaluator::BuildColorMap(std::vector<Elem>& elems, SourceLoc loc) {
    using Entries = std::vector<scene::ColorMapEntry>;
    BlockReader r(*this, elems, loc, "color_map");
    auto map = std::make_shared<Entries>();
    if (r.PeekValue(ValueKind::ColorMap)) {
        *map = *std::get<std::shared_ptr<const Entries>>(r.Next().value.ref);
        if (!r.AtEnd()) r.Unexpected();
    }
    while (!r.AtEnd()) {
        if (!r.PeekValue(ValueKind::Array)) r.Unexpected();
        const Elem& el = r.Next();
        const std::vector<Value>& items = el.value.Arr()->elems;
        // A colour, as POV-Ray wants it here: `rgb <...>`, `color ...` or a colour identifier
        // (a bare vector is its "Expected 'color'" error).
        auto isColor = [](const Value& v) { return v.kind == ValueKind::Color; };
        if (items.empty() || items[0].kind != ValueKind::Float)
            Fail(el.loc, "color_map: an entry starts with its value, a float: [value colour]");
        if (items.size() == 2 && isColor(items[1])) {
            map->push_back({items[0].num[0], ToColor(items[1], el.loc)});
        } else if (items.size() == 4 && items[1].kind == ValueKind::Float && isColor(items[2]) &&
                   isColor(items[3])) {
            // The old form: from value1 colour1 to value2 colour2.
            map->push_back({items[0].num[0], ToColor(items[2], el.loc)});
            map->push_back({items[1].num[0], ToColor(items[3], el.loc)});
        } else {
            Fail(el.loc,
                 "color_map: an entry is [value colour] or [value1 value2 colour1 colour2] "
                 "(POV-Ray: \"Illegal expression syntax in color_map.\")");
        }
        if (map->size() > scene::kMaxColorMapEntries)
            Fail(el.loc, "color_map: more than " + std::to_string(scene::kMaxColorMapEntries) +
                             " entries (POV-Ray's limit: \"Blend_Map too long.\")");
    }
    if (map->empty())
        Fail(loc,
             "color_map: no entries (POV-Ray: \"Must have at least one color in color map.\")");
    Value v;
    v.kind = ValueKind::ColorMap;
    v.ref = std::shared_ptr<const Entries>(std::move(map));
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
        } else if (r.PeekValue(ValueKind::Warp)) {
            Unsupported(r.Next().loc, "texture warp",
                        "a warp of a texture (outside its pigment) is not drawn by nsc yet and "
                        "is ignored");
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
