// normal { }, slope_map { } and normal_map { }, read as POV-Ray 3.7's Parse_Tnormal and
// Parse_Pattern read them: an optional declared normal, the pattern with its own values (the
// same reader pigments use, ReadPatternPart), then the amount (`bumps 0.5`), then modifiers in
// any order. The amount may also follow a declared normal alone (`normal { N 0.3 }`), as
// POV-Ray's pattern part is optional there.
#include <algorithm>
#include <iterator>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "lang/build/builders.h"
#include "lang/build/transform_inverse.h"

namespace nsc::lang {

namespace {

using NormalKind = scene::Normal::Kind;
using PatternKind = scene::Pattern::Kind;

// What a normal cannot be drawn from yet (every named pattern is read before this list is
// looked at); a normal of one is warned about and dropped. A table, kept dense.
// clang-format off
constexpr std::string_view kMissingPatterns[] = {
    "object", "uv_mapping",
};
// Their modifiers, skipped with their values (warned once each).
constexpr std::string_view kMissingModifiers[] = {
    "form", "offset", "solid", "repeat", "exponent", "exterior", "interior", "warp",
    "number_of_sides", "number_of_tiles", "pattern", "max_iteration", "precision", "slice",
    "interpolate", "use_alpha", "use_color", "use_colour", "use_index",
};
// clang-format on

bool InList(std::span<const std::string_view> list, const std::string& word) {
    return std::find(list.begin(), list.end(), word) != list.end();
}

NormalKind KindOfPattern(PatternKind kind) {
    switch (kind) {
        case PatternKind::Bumps:
            return NormalKind::Bumps;
        case PatternKind::Dents:
            return NormalKind::Dents;
        case PatternKind::Ripples:
            return NormalKind::Ripples;
        case PatternKind::Waves:
            return NormalKind::Waves;
        case PatternKind::Wrinkles:
            return NormalKind::Wrinkles;
        case PatternKind::Quilted:
            return NormalKind::Quilted;
        default:
            return NormalKind::Pattern;
    }
}

// POV-Ray stores the amount and the accuracy of a normal in single precision.
double Single(double v) {
    return static_cast<double>(static_cast<float>(v));
}

// A normal nsc does not draw is a normal value without a description (warned about where it
// was written): using it leaves the surface's own normal.
const std::shared_ptr<const scene::Normal>& NormalPtr(const Value& v) {
    return std::get<std::shared_ptr<const scene::Normal>>(v.ref);
}

// For a map's entry: the normal, or for one nsc does not draw, one that tilts nothing.
std::shared_ptr<const scene::Normal> EntryNormal(const Value& v) {
    if (const auto& p = NormalPtr(v)) return p;
    scene::Normal flat;
    flat.kind = NormalKind::Bumps;
    flat.amount = 0.0;
    return std::make_shared<const scene::Normal>(flat);
}

// The value of a bump_map { } block (image_maps.cpp marks it), not a declared normal.
bool IsBumpMapBlock(const Value& v) {
    return v.kind == ValueKind::Normal && v.n == 1 && NormalPtr(v) &&
           NormalPtr(v)->kind == NormalKind::BumpMap;
}

Value NormalValue(std::shared_ptr<const scene::Normal> normal) {
    Value v;
    v.kind = ValueKind::Normal;
    v.ref = std::move(normal);
    return v;
}

}  // namespace

Value Evaluator::BuildNormal(std::vector<Elem>& elems, SourceLoc loc, bool droppedBlock) {
    // #default's normal { } is read now, not inside a texture read within it.
    const bool forDefault = readingDefault_;
    readingDefault_ = false;
    BlockReader r(*this, elems, loc, "normal", /*keepFunctions=*/true);
    // POV-Ray starts a normal from the #default one, or from a declared one named first.
    scene::Normal n = defaultTexture_.normal   ? *defaultTexture_.normal
                      : defaultNormalTemplate_ ? *defaultNormalTemplate_
                                               : scene::Normal{};
    bool hasPattern = defaultTexture_.normal.has_value();
    bool skipped = droppedBlock;  ///< something nsc does not draw was dropped (and warned)
    if (r.PeekValue(ValueKind::Normal) && !IsBumpMapBlock(r.Peek().value)) {
        if (const auto& declared = NormalPtr(r.Next().value)) {
            n = *declared;
            hasPattern = true;
        } else {
            skipped = true;
        }
    }
    // The amount may come right after the pattern part (or where it could have been).
    bool amountAllowed = true;
    // A block pattern's list of normals (`checker normal {...} normal {...}`) is its map: at
    // most one normal per block value (checker and brick two, hexagon three, square four,
    // triangular and cubic six); when some are given, the missing ones are the #default
    // normal (none: flat), as POV-Ray's Parse_Blend_List fills them.
    std::vector<scene::NormalMapEntry> blockNormals;
    auto readBlockNormals = [&](PatternKind kind) {
        blockNormals.clear();
        const std::size_t count = scene::DefaultColorMap(kind).size();
        while (blockNormals.size() < count && r.PeekValue(ValueKind::Normal))
            blockNormals.push_back(
                {static_cast<double>(blockNormals.size()), EntryNormal(r.Next().value)});
        if (blockNormals.empty()) return;
        const Value fill = NormalValue(
            defaultTexture_.normal ? std::make_shared<const scene::Normal>(*defaultTexture_.normal)
                                   : nullptr);
        while (blockNormals.size() < count)
            blockNormals.push_back({static_cast<double>(blockNormals.size()), EntryNormal(fill)});
    };
    // The modifier keyword `word` next, which only `owner` takes: read, or an error there.
    auto accept = [&](const char* word, NormalKind kind, const char* owner) {
        if (!r.PeekKeyword(word)) return false;
        const SourceLoc at = r.Next().loc;
        if (n.kind != kind)
            Fail(at, std::string("normal: '") + word + "' is only for " + owner +
                         " (POV-Ray: \"Cannot use " + word + " with this pattern.\")");
        return true;
    };
    while (!r.AtEnd()) {
        glm::dmat4 m, inverse;
        const bool amountHere = amountAllowed;
        amountAllowed = false;
        if (amountHere && r.PeekNumeric()) {
            n.amount = Single(r.NextFloat("the bump size"));
        } else if (ReadTransform(*this, r, m, &inverse)) {
            n.patternFromWorld = n.patternFromWorld * inverse;
        } else if (r.PeekValue(ValueKind::Normal) && IsBumpMapBlock(r.Peek().value)) {
            // bump_map { }: the image is the pattern; its bump_size, if given, the amount.
            const Value& v = r.Next().value;
            const scene::Normal& bump = *NormalPtr(v);
            n.kind = NormalKind::BumpMap;
            n.image = bump.image;
            if (v.num[0] != 0.0) n.amount = bump.amount;
            n.normalMap.clear();
            hasPattern = amountAllowed = true;
        } else if (ReadFunctionPattern(*this, r, n.pattern)) {
            // `function { F(x, y, z) }`: its value's gradient tilts the normal.
            n.kind = NormalKind::Pattern;
            n.normalMap.clear();
            hasPattern = amountAllowed = true;
        } else if (r.PeekValue(ValueKind::Warp)) {
            // A warp acts on the pattern's point, after the transforms given before it.
            ReadWarp(r, n.pattern, n.patternFromWorld);
        } else if (PeekPatternName(*this, r)) {
            blockNormals.clear();
            ReadPatternPart(*this, r, n.pattern, readBlockNormals);
            n.kind = KindOfPattern(n.pattern.kind);
            if (n.kind == NormalKind::Quilted) n.control0 = n.control1 = 1.0;
            n.normalMap = blockNormals;
            hasPattern = true;
            amountAllowed = true;
        } else if (r.PeekValue(ValueKind::PigmentPattern)) {
            // pigment_pattern { P }: the generic normal of P's greyscale.
            ReadPatternPart(*this, r, n.pattern, nullptr);
            n.kind = NormalKind::Pattern;
            n.normalMap.clear();
            hasPattern = amountAllowed = true;
        } else if (r.AcceptKeyword("average")) {
            // Its normal_map's entries, weighted by their values (POV-Ray's ComputeAverage).
            n.kind = NormalKind::Average;
            n.normalMap.clear();
            hasPattern = true;
        } else if (r.AcceptKeyword("quilted")) {
            n.kind = NormalKind::Quilted;
            n.control0 = n.control1 = 1.0;
            n.normalMap.clear();
            hasPattern = amountAllowed = true;
        } else if (r.AcceptKeyword("facets")) {
            n.kind = NormalKind::Facets;
            n.facetsSize = 0.1;
            n.facetsCoords = 0.0;
            n.facetsMetric = 2.0;
            n.normalMap.clear();
            hasPattern = amountAllowed = true;
        } else if (r.AcceptKeyword("bump_size")) {
            n.amount = Single(r.NextFloat("the bump_size"));
        } else if (r.AcceptKeyword("accuracy")) {
            const SourceLoc at = r.HereLoc();
            n.accuracy = Single(r.NextFloat("the accuracy"));
            if (!(n.accuracy > 0.0))
                Fail(at,
                     "normal: accuracy must be > 0 (it is the distance the slope is "
                     "sampled over)");
        } else if (r.AcceptKeyword("no_bump_scale")) {
            n.noBumpScale = true;
        } else if (accept("control0", NormalKind::Quilted, "quilted")) {
            n.control0 = r.NextFloat("the control0 value");
        } else if (accept("control1", NormalKind::Quilted, "quilted")) {
            n.control1 = r.NextFloat("the control1 value");
        } else if (accept("size", NormalKind::Facets, "facets")) {
            n.facetsSize = r.NextFloat("the facets size");
        } else if (accept("coords", NormalKind::Facets, "facets")) {
            n.facetsCoords = r.NextFloat("the facets coords");
        } else if (n.pattern.kind != scene::Pattern::Kind::Crackle &&
                   accept("metric", NormalKind::Facets, "facets")) {
            // (crackle's own metric is read with its pattern, below)
            n.facetsMetric = r.NextVec3("the facets metric").x;  // POV-Ray uses only x
        } else if (r.PeekValue(ValueKind::SlopeMap)) {
            if (n.kind == NormalKind::Facets)
                Fail(r.Peek().loc, "normal: facets takes no slope_map");
            n.slopeMap = *std::get<std::shared_ptr<const std::vector<scene::SlopeMapEntry>>>(
                r.Next().value.ref);
        } else if (r.PeekValue(ValueKind::NormalMap)) {
            if (n.kind == NormalKind::Facets)
                Fail(r.Peek().loc,
                     "normal: facets takes no normal_map (POV-Ray: \"Cannot use "
                     "normal_map with this normal type.\")");
            n.normalMap = *std::get<std::shared_ptr<const std::vector<scene::NormalMapEntry>>>(
                r.Next().value.ref);
        } else if (ReadPatternPart(*this, r, n.pattern, nullptr)) {
        } else if (r.PeekValue(ValueKind::Normal) && !NormalPtr(r.Peek().value)) {
            // A declared normal nsc does not draw (warned where it was declared).
            r.Next();
            skipped = true;
            hasPattern = false;
            amountAllowed = true;
        } else if (!r.AtEnd() && r.Peek().isKeyword &&
                   (InList(kMissingPatterns, Name(r.Peek().sym)) ||
                    InList(kMissingModifiers, Name(r.Peek().sym)))) {
            const std::string word = Name(r.Peek().sym);
            const bool pattern = InList(kMissingPatterns, word);
            Unsupported(r.Next().loc, "normal " + word,
                        "'" + word + "' in a normal is not drawn by nsc yet" +
                            (pattern ? ": the normal is ignored" : " and is ignored"));
            while (!r.AtEnd() && !r.Peek().isKeyword &&
                   (r.Peek().value.IsNumeric() || r.Peek().value.kind == ValueKind::Normal ||
                    r.Peek().value.kind == ValueKind::Object ||
                    r.Peek().value.kind == ValueKind::String))
                r.Next();
            if (pattern) {
                skipped = true;
                hasPattern = false;
            }
            amountAllowed = pattern;
        } else {
            r.Unexpected();
        }
    }
    if (!hasPattern) {
        // What nsc cannot draw leaves the surface's own normal, as if no normal were given.
        if (skipped) return NormalValue(nullptr);
        if (forDefault) {
            defaultNormalTemplate_ = n;
            return NormalValue(nullptr);
        }
        Fail(loc, "normal: no pattern given (POV-Ray: \"No normal type given.\")");
    }
    if (n.kind == NormalKind::Average && n.normalMap.empty())
        Fail(loc, "normal: average needs a normal_map (POV-Ray: \"Average must have map.\")");
    if ((n.kind == NormalKind::Quilted || n.kind == NormalKind::Facets) && !n.normalMap.empty()) {
        Unsupported(loc, "normal_map of quilted",
                    "a normal_map of quilted is not drawn by nsc yet: the map is ignored");
        n.normalMap.clear();
    }
    CheckPatternParameters(*this, n.pattern, loc);
    // POV-Ray hands no_bump_scale to the first entry of a normal_map only (NormalBlendMap::Post).
    if (n.noBumpScale && !n.normalMap.empty()) {
        auto first = std::make_shared<scene::Normal>(*n.normalMap.front().normal);
        first->noBumpScale = true;
        n.normalMap.front().normal = std::move(first);
    }
    return NormalValue(std::make_shared<const scene::Normal>(std::move(n)));
}

// slope_map { [value <height, slope>] ... }: entries as given, as POV-Ray keeps them (a float
// alone is both height and slope, as POV-Ray's Parse_UV_Vect promotes it).
Value Evaluator::BuildSlopeMap(std::vector<Elem>& elems, SourceLoc loc) {
    using Entries = std::vector<scene::SlopeMapEntry>;
    BlockReader r(*this, elems, loc, "slope_map");
    auto map = std::make_shared<Entries>();
    if (r.PeekValue(ValueKind::SlopeMap)) {
        *map = *std::get<std::shared_ptr<const Entries>>(r.Next().value.ref);
        if (!r.AtEnd()) r.Unexpected();
    }
    while (!r.AtEnd()) {
        if (!r.PeekValue(ValueKind::Array)) r.Unexpected();
        const Elem& el = r.Next();
        const std::vector<Value>& items = el.value.Arr()->elems;
        if (items.size() != 2 || items[0].kind != ValueKind::Float || !items[1].IsNumeric())
            Fail(el.loc, "slope_map: an entry is [value <height, slope>]");
        const Value& hs = items[1];
        const double height = hs.num[0];
        const double slope = hs.n >= 2 ? hs.num[1] : hs.num[0];
        if (!std::isfinite(items[0].num[0]) || !std::isfinite(height) || !std::isfinite(slope))
            Fail(el.loc, "slope_map: an entry is not a finite number");
        map->push_back({items[0].num[0], height, slope});
        if (map->size() > scene::kMaxColorMapEntries)
            Fail(el.loc, "slope_map: more than " + std::to_string(scene::kMaxColorMapEntries) +
                             " entries (POV-Ray's limit: \"Blend_Map too long.\")");
    }
    if (map->empty()) Fail(loc, "slope_map: no entries");
    Value v;
    v.kind = ValueKind::SlopeMap;
    v.ref = std::shared_ptr<const Entries>(std::move(map));
    return v;
}

Value Evaluator::BuildNormalMapEntry(std::vector<Elem>& elems, SourceLoc loc) {
    // The value may be left out: the entries of `average` are weights, 1 unless given.
    const bool hasValue =
        !elems.empty() && !elems.front().isKeyword && elems.front().value.kind == ValueKind::Float;
    auto arr = std::make_shared<ArrayValue>();
    arr->isList = true;
    arr->elems.push_back(hasValue ? elems.front().value : Value::Float(1.0));
    std::vector<Elem> body(std::make_move_iterator(elems.begin() + (hasValue ? 1 : 0)),
                           std::make_move_iterator(elems.end()));
    arr->elems.push_back(NormalValue(EntryNormal(BuildNormal(body, loc))));
    arr->dims.push_back(2);
    Value v;
    v.kind = ValueKind::Array;
    v.ref = std::move(arr);
    return v;
}

// normal_map { [value normal body] ... }: entries as given.
Value Evaluator::BuildNormalMap(std::vector<Elem>& elems, SourceLoc loc) {
    using Entries = std::vector<scene::NormalMapEntry>;
    BlockReader r(*this, elems, loc, "normal_map");
    auto map = std::make_shared<Entries>();
    if (r.PeekValue(ValueKind::NormalMap)) {
        *map = *std::get<std::shared_ptr<const Entries>>(r.Next().value.ref);
        if (!r.AtEnd()) r.Unexpected();
    }
    while (!r.AtEnd()) {
        if (!r.PeekValue(ValueKind::Array)) r.Unexpected();
        const Elem& el = r.Next();
        const std::vector<Value>& items = el.value.Arr()->elems;
        if (items.size() != 2 || items[0].kind != ValueKind::Float ||
            items[1].kind != ValueKind::Normal)
            Fail(el.loc, "normal_map: an entry is [value normal { ... }]");
        if (!std::isfinite(items[0].num[0]))
            Fail(el.loc, "normal_map: an entry's value is not a finite number");
        map->push_back({items[0].num[0], EntryNormal(items[1])});
        if (map->size() > scene::kMaxColorMapEntries)
            Fail(el.loc, "normal_map: more than " + std::to_string(scene::kMaxColorMapEntries) +
                             " entries (POV-Ray's limit: \"Blend_Map too long.\")");
    }
    if (map->empty()) Fail(loc, "normal_map: no entries");
    Value v;
    v.kind = ValueKind::NormalMap;
    v.ref = std::shared_ptr<const Entries>(std::move(map));
    return v;
}

}  // namespace nsc::lang
