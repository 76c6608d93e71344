// Textures: pigment, colour map and texture blocks, with POV-Ray's defaults (the finish and
// interior: finish.cpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <span>
#include <string_view>

#include <glm/gtc/matrix_inverse.hpp>

#include "lang/build/builders.h"
#include "lang/build/transform_inverse.h"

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
    "agate", "average", "boxed", "bozo", "brick", "bumps", "cells", "crackle", "cubic",
    "cylindrical", "dents", "facets", "gradient", "granite", "hexagon", "julia", "leopard",
    "magnet", "mandel", "marble", "onion", "planar", "quilted", "radial", "ripples", "spherical",
    "spiral1", "spiral2", "spotted", "square", "triangular", "waves", "wood", "wrinkles",
    // their modifiers
    "accuracy", "agate_turb", "altitude", "brick_size", "bump_size", "control0", "control1",
    "coords", "cubic_wave", "exponent", "exterior", "form", "frequency", "interior",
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

bool IsImagePigment(const Value& v) {
    const auto& p = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
    return p.kind == scene::Pigment::Kind::ImageMap || p.kind == scene::Pigment::Kind::ImagePattern;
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
    // colour or a pigment; the ones not given keep POV-Ray's default colours. A pigment
    // given makes the block a pattern of pigments (blockPigments, null for a colour).
    std::vector<scene::Color> blockColors;
    std::vector<std::shared_ptr<const scene::Pigment>> blockPigments;
    SourceLoc mapAt = loc;  ///< where the pigment_map was given
    auto readBlockColors = [&](PatternKind kind) {
        std::string name;
        for (const scene::PatternName& n : scene::kPatternNames)
            if (n.kind == kind) name = n.name;
        const std::span<const scene::ColorMapEntry> defaults = scene::DefaultColorMap(kind);
        blockColors.clear();
        blockPigments.clear();
        for (const scene::ColorMapEntry& e : defaults) blockColors.push_back(e.color);
        blockPigments.resize(blockColors.size());
        bool colors = false, pigments = false;
        for (std::size_t i = 0; i < blockColors.size(); ++i) {
            const SourceLoc at = r.HereLoc();
            if (r.PeekNumeric() ? pigments : (colors && r.PeekValue(ValueKind::Pigment)))
                Fail(at, name +
                             ": its entries are all colours or all pigments (POV-Ray: "
                             "\"No matching } in 'pigment'\")");
            if (r.PeekNumeric()) {
                colors = true;
                blockColors[i] = r.NextColor("a " + name + " colour");
            } else if (r.PeekValue(ValueKind::Pigment)) {
                pigments = true;
                // `checker pigment {...} pigment {...}`: a pattern of pigments.
                blockPigments[i] =
                    std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
            } else {
                break;
            }
        }
    };
    while (!r.AtEnd()) {
        glm::dmat4 m, inverse;
        if (ReadTransform(*this, r, m, &inverse)) {
            p.patternFromWorld = p.patternFromWorld * inverse;
        } else if (PeekPatternName(*this, r)) {
            blockColors.clear();
            blockPigments.clear();
            ReadPatternPart(*this, r, p.pattern, readBlockColors);
            if (IsBlockPattern(p.pattern.kind)) p.pigmentMap.clear();
            if (std::any_of(blockPigments.begin(), blockPigments.end(),
                            [](const auto& sub) { return sub != nullptr; })) {
                // The block's entries 0, 1, 2 are its pigments; the ones not given are black
                // (POV-Ray's new pigment), not the pattern's default colours.
                p.kind = scene::Pigment::Kind::Pattern;
                p.colorMap.clear();
                for (std::size_t i = 0; i < blockColors.size(); ++i) {
                    std::shared_ptr<const scene::Pigment> sub = blockPigments[i];
                    if (!sub) sub = std::make_shared<const scene::Pigment>(scene::Pigment{});
                    p.pigmentMap.push_back({static_cast<double>(i), std::move(sub)});
                }
            } else if (p.pattern.kind == PatternKind::Checker) {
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
            if (p.kind == scene::Pigment::Kind::Pattern && p.pattern.kind == PatternKind::Object)
                Fail(r.Peek().loc,
                     "pigment: the object pattern takes its two colours in its block, not a "
                     "color_map (POV-Ray: \"Cannot use color_map with this pattern type.\")");
            checkerAsPattern();
            p.colorMap = *std::get<std::shared_ptr<const std::vector<scene::ColorMapEntry>>>(
                r.Next().value.ref);
            p.pigmentMap.clear();
        } else if (r.PeekValue(ValueKind::PigmentMap)) {
            // One map per pigment, as POV-Ray: a pigment_map replaces a colour map.
            mapAt = r.Peek().loc;
            checkerAsPattern();
            p.pigmentMap = *std::get<std::shared_ptr<const std::vector<scene::PigmentMapEntry>>>(
                r.Next().value.ref);
            p.colorMap.clear();
        } else if (r.PeekValue(ValueKind::PigmentPattern)) {
            // pigment_pattern { P }: the pattern is P's greyscale.
            ReadPatternPart(*this, r, p.pattern, nullptr);
            p.kind = scene::Pigment::Kind::Pattern;
        } else if (r.PeekValue(ValueKind::Pigment) && r.Peek().value.n == 2) {
            // object { O c1, c2 } after a modifier: the object pattern with its list.
            const auto& op = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
            p.kind = scene::Pigment::Kind::Pattern;
            p.pattern.kind = op.pattern.kind;
            p.pattern.object = op.pattern.object;
            p.colorMap = op.colorMap;
            p.pigmentMap = op.pigmentMap;
        } else if (ReadPatternPart(*this, r, p.pattern, nullptr)) {
            checkerAsPattern();
        } else if (r.PeekValue(ValueKind::Pigment) && IsImagePigment(r.Peek().value)) {
            // image_map { } / image_pattern { } after a modifier: the pattern is the image, the
            // modifiers read so far stay.
            const auto& image =
                *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
            p.kind = image.kind;
            p.image = image.image;
        } else if (r.AcceptKeyword("uv_mapping")) {
            p.uvMapping = true;
        } else if (r.PeekNumeric()) {
            p.kind = scene::Pigment::Kind::Solid;
            p.color1 = r.NextColor("the pigment colour");
        } else if (r.AcceptKeyword("average")) {
            // average pigment_map { [w P] ... }: the entries' weighted mean.
            p.kind = scene::Pigment::Kind::Pattern;
            p.average = true;
        } else if (r.AcceptKeyword("quick_color") || r.AcceptKeyword("quick_colour")) {
            // POV-Ray uses it only in low-quality renders (+Q5 and below): read, not drawn.
            r.NextColor("the quick_color");
        } else if (SkipPatternWord(*this, r, ValueKind::Pigment)) {
            // A pattern nsc lacks (crackle, ...): the pigment keeps what it had.
        } else {
            r.Unexpected();
        }
    }
    CheckMapValues(*this, p, mapAt);
    CheckPatternParameters(*this, p.pattern, loc);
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

Value Evaluator::BuildTexture(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "texture");
    scene::Texture t = defaultTexture_;  // POV-Ray starts every texture from the #default one
    // The pattern of textures is given in this block (not declared): the object pattern's
    // `object { O texture {A}, texture {B} }` (a texture value of two entries) is.
    bool patternHere = false;
    if (r.PeekValue(ValueKind::Texture)) {
        patternHere = r.Peek().value.n == 2;
        t = *std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
    }
    // `checker texture {A} texture {B}` (checker and brick two, hexagon three, square four,
    // triangular and cubic six: one per block value): the block's entries; the ones not given
    // are the #default texture.
    auto readBlockTextures = [&](scene::Pattern::Kind kind) {
        const std::size_t count = scene::DefaultColorMap(kind).size();
        t.textureMap.clear();
        for (std::size_t i = 0; i < count; ++i) {
            std::shared_ptr<const scene::Texture> sub;
            if (r.PeekValue(ValueKind::Texture))
                sub = std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
            else
                sub = std::make_shared<const scene::Texture>(defaultTexture_);
            t.textureMap.push_back({static_cast<double>(i), std::move(sub)});
        }
    };
    bool patterned = !t.textureMap.empty();
    SourceLoc mapAt = loc;  ///< where the texture_map was given
    bool uvMapping = false;
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (r.AcceptKeyword("uv_mapping")) {
            uvMapping = true;  // the texture's pigment reads the surface's (u, v)
        } else if (ReadTransform(*this, r, m)) {
            TransformTexture(t, m);
        } else if (PeekPatternName(*this, r) || r.PeekValue(ValueKind::PigmentPattern)) {
            // A pattern of textures: its map is a texture_map or the block's textures.
            if (!patterned) {
                t.pattern = scene::Pattern{};
                t.patternFromWorld = glm::dmat4(1.0);
                t.layersBelow.clear();
            }
            patterned = patternHere = true;
            ReadPatternPart(*this, r, t.pattern, readBlockTextures);
        } else if (patterned && ReadPatternPart(*this, r, t.pattern, nullptr)) {
        } else if (r.PeekValue(ValueKind::TextureMap)) {
            mapAt = r.Peek().loc;
            t.textureMap = *std::get<std::shared_ptr<const std::vector<scene::TextureMapEntry>>>(
                r.Next().value.ref);
            if (!patterned) {
                t.pattern = scene::Pattern{};
                t.patternFromWorld = glm::dmat4(1.0);
                t.layersBelow.clear();
            }
            patterned = patternHere = true;
        } else if (r.AcceptKeyword("average")) {
            t.average = true;
            patterned = patternHere = true;
        } else if (r.PeekValue(ValueKind::Texture)) {
            // A texture after the first is a layer on top (`texture { texture {A} texture {B} }`,
            // as the parser gives a declared layered texture).
            const SourceLoc at = r.Peek().loc;
            LayerTexture(*this, at, t,
                         *std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref));
        } else if (r.PeekValue(ValueKind::Pigment)) {
            t.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
        } else if (r.PeekValue(ValueKind::Finish)) {
            t.finish = *std::get<std::shared_ptr<const scene::Finish>>(r.Next().value.ref);
        } else if (r.AcceptKeyword("quick_color") || r.AcceptKeyword("quick_colour")) {
            // POV-Ray uses it only in low-quality renders (+Q5 and below): read, not drawn.
            r.NextColor("the quick_color");
        } else if (r.PeekValue(ValueKind::Normal)) {
            // One nsc does not draw (warned) leaves the texture's normal as it was.
            if (const auto& n = std::get<std::shared_ptr<const scene::Normal>>(r.Next().value.ref))
                t.normal = *n;
        } else if (r.PeekValue(ValueKind::Object)) {
            Unsupported(r.Next().loc, "object pattern",
                        "the object pattern is not drawn by nsc yet and is ignored");
            patternHere = true;  // a pattern of textures for POV-Ray: it takes warps
        } else if (r.PeekValue(ValueKind::Warp)) {
            ReadTextureWarp(*this, r, t, patternHere);
        } else if (SkipPatternWord(*this, r, ValueKind::Texture)) {
            patternHere = true;  // a pattern nsc lacks (or its modifier): warps are POV-Ray's
        } else {
            r.Unexpected();
        }
    }
    CheckMapValues(*this, t, mapAt);
    if (patterned) CheckPatternParameters(*this, t.pattern, loc);
    if (patterned && t.textureMap.empty())
        Fail(loc,
             "texture: a pattern of textures needs a texture_map (POV-Ray: \"Patterned "
             "texture must have texture_map.\")");
    if (uvMapping) t.pigment.uvMapping = true;
    Value v;
    v.kind = ValueKind::Texture;
    v.ref = std::make_shared<const scene::Texture>(t);
    return v;
}

void Evaluator::RunDefault(const Item& item) {
    std::vector<Elem> elems;
    {
        readingDefault_ = true;
        struct Restore {
            bool& flag;
            ~Restore() { flag = false; }
        } restore{readingDefault_};
        Expand(item.body, &elems);
    }
    BlockReader r(*this, elems, item.loc, "#default");
    while (!r.AtEnd()) {
        const Elem& el = r.Peek();
        if (el.isKeyword) r.Unexpected();
        const Value& v = el.value;
        if (v.kind == ValueKind::Texture) {
            defaultTexture_ = *std::get<std::shared_ptr<const scene::Texture>>(v.ref);
            if (!defaultTexture_.textureMap.empty())
                Fail(el.loc,
                     "#default: the default texture cannot be a pattern of textures (POV-Ray: "
                     "\"Default texture cannot be material map or tiles.\")");
        } else if (v.kind == ValueKind::Pigment)
            defaultTexture_.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
        else if (v.kind == ValueKind::Finish)
            defaultTexture_.finish = *std::get<std::shared_ptr<const scene::Finish>>(v.ref);
        else if (v.kind == ValueKind::Normal) {
            if (const auto& n = std::get<std::shared_ptr<const scene::Normal>>(v.ref))
                defaultTexture_.normal = *n;
        } else if (v.kind != ValueKind::None)  // None: an ignored block, warned
            r.Unexpected();
        r.Next();
    }
}

}  // namespace nsc::lang
