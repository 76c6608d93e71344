// Blocks: `keyword { ... }` classified once per keyword, expanded, and handed to its builder.
#include <set>
#include <string>

#include "lang/build/builders.h"
#include "lang/build/shape_table.h"
#include "lang/build/trim_builder.h"

namespace nsc::lang {

bool Evaluator::IsIgnoredBlock(const std::string& kw) const {
    // clang-format off
    static const std::set<std::string> ignored = {
        "photons",
        "media",
        "radiosity",
        "subsurface",
        "mm_per_unit",
        "density_map",
        "density",
        "light_group",
    };
    // clang-format on
    return ignored.count(kw) > 0;
}

namespace {

// A light's looks_like and projected_through: an object the light keeps (lang/build/lights.cpp).
bool IsLightPart(const std::string& kw) {
    return kw == "looks_like" || kw == "projected_through";
}

// mesh2's blocks: lists of values (lang/build/mesh2_builder.cpp).
bool IsMesh2List(const std::string& kw) {
    return kw == "vertex_vectors" || kw == "normal_vectors" || kw == "uv_vectors" ||
           kw == "texture_list" || kw == "face_indices" || kw == "normal_indices" ||
           kw == "uv_indices";
}

}  // namespace

Evaluator::BlockClass Evaluator::ClassifyBlock(Sym keyword) {
    // Blocks are classified by keyword once per name: the evaluator dispatches on the class
    // instead of comparing the keyword's text for every block it runs.
    if (keyword >= blockClass_.size())
        blockClass_.resize(std::max<std::size_t>(keyword + 1, blockClass_.size() * 2),
                           BlockClass::Unknown);
    BlockClass& c = blockClass_[keyword];
    if (c != BlockClass::Unknown) return c;
    // Objects that are not shapes of the shape table (objects.cpp builds them).
    static const std::set<std::string, std::less<>> otherObjects = {
        "union", "difference", "intersection", "merge", "object", "light_source",
    };
    const std::string& kw = Name(keyword);
    c = IsIgnoredBlock(kw)                          ? BlockClass::Ignored
        : kw == "mesh_camera"                       ? BlockClass::KeywordOnly
        : kw == "spline"                            ? BlockClass::Spline
        : IsLightPart(kw)                           ? BlockClass::LightPart
        : IsTrimBlock(kw)                           ? BlockClass::TrimPart
        : IsUnsupportedShape(kw)                    ? BlockClass::Unsupported
        : kw == "pigment"                           ? BlockClass::Pigment
        : (kw == "color_map" || kw == "colour_map") ? BlockClass::ColorMap
        : kw == "pigment_map"                       ? BlockClass::PigmentMap
        : kw == "texture_map"                       ? BlockClass::TextureMap
        : kw == "tiles"                             ? BlockClass::Tiles
        : kw == "interior_texture"                  ? BlockClass::InteriorTexture
        : kw == "material"                          ? BlockClass::Material
        : kw == "pigment_pattern"                   ? BlockClass::PigmentPattern
        : kw == "warp"                              ? BlockClass::Warp
        : kw == "clipped_by" || kw == "bounded_by"  ? BlockClass::ClipBound
        : kw == kMapEntry                           ? BlockClass::MapEntry
        : kw == "finish"                            ? BlockClass::Finish
        : kw == "normal"                            ? BlockClass::Normal
        : kw == "slope_map"                         ? BlockClass::SlopeMap
        : kw == "normal_map"                        ? BlockClass::NormalMap
        : kw == "texture"                           ? BlockClass::Texture
        : kw == "interior"                          ? BlockClass::Interior
        : kw == "camera"                            ? BlockClass::Camera
        : kw == "transform"                         ? BlockClass::Transform
        : kw == "global_settings"                   ? BlockClass::GlobalSettings
        : kw == "background"                        ? BlockClass::Background
        : kw == "sky_sphere"                        ? BlockClass::SkySphere
        : kw == "fog"                               ? BlockClass::Fog
        : kw == "rainbow"                           ? BlockClass::Rainbow
        : kw == "image_map" || kw == "image_pattern" || kw == "bump_map" || kw == "material_map"
            ? BlockClass::ImageBlock
        : (kw == "u_knots" || kw == "v_knots" || kw == "points" || kw == "reflection" ||
           kw == "slope" || kw == "irid" || kw == "function" || kw == "contained_by" ||
           IsMesh2List(kw) || kw == "knots")
            ? BlockClass::List
        : FindShapeKind(kw) || otherObjects.count(kw) ? BlockClass::Object
                                                      : BlockClass::Bad;
    return c;
}

Value Evaluator::EvalBlock(const Item& block) {
    // A keyword a condition chooses (`#if (C) merge { #else union { #end ... }`).
    const Sym keyword = block.exprs.empty() || IsTrue(EvalFloat(*block.exprs[0]))
                            ? block.sym
                            : block.extra->elseKeyword;
    BlockClass c = ClassifyBlock(keyword);
    if (c == BlockClass::Ignored) {
        const std::string& kw = Name(keyword);
        Unsupported(block.loc, kw + "{}",
                    "'" + kw + " { ... }' is not supported by nsc and is ignored");
        MarkUsed(block.body);
        return Value{};
    }
    if (c == BlockClass::Unsupported) {
        // POV-Ray's include files declare many such shapes (shapes.inc, shapes_old.inc); a
        // scene that only includes them must still run. The object is an empty union that
        // renders nothing, and the user is told once per kind.
        const std::string& kw = Name(keyword);
        if (FirstTime(kw + "{obj}"))
            Warn(block.loc, "the object '" + kw +
                                "' is not supported by nsc and renders "
                                "nothing");
        MarkUsed(block.body);
        std::vector<Elem> none;
        placeholderObject_ = true;
        Value v = BuildObject(names_.Intern("union"), none, block.loc);
        placeholderObject_ = false;
        return v;
    }
    if (c == BlockClass::Bad) Fail(block.loc, "unknown block '" + Name(keyword) + " { ... }'");
    std::vector<Elem> elems;
    elems.reserve(block.body.size() + 4);
    // The entries of a pigment_map or texture_map are bodies read as pigments or textures;
    // a normal_map's entries hold normal bodies (`[0.5 bumps scale 2]`), not lists of values:
    // its direct children know it by normalMapEntries_.
    const bool normalMapEntry = c == BlockClass::MapEntry && normalMapEntries_;
    const BlockClass entryOf = mapEntryOf_;
    // sphere { } and cylinder { } right inside a blob are its components (blob_builder.cpp).
    const bool blobComponent = blobBody_ && c == BlockClass::Object &&
                               (Name(keyword) == "sphere" || Name(keyword) == "cylinder");
    {
        mapEntryOf_ = c;
        const bool outer = normalMapEntries_;
        normalMapEntries_ = c == BlockClass::NormalMap;
        const bool outerBlob = blobBody_;
        blobBody_ = c == BlockClass::Object && Name(keyword) == "blob";
        struct RestoreBlob {
            bool& flag;
            bool value;
            ~RestoreBlob() { flag = value; }
        } restoreBlob{blobBody_, outerBlob};
        struct Restore {
            bool& flag;
            bool value;
            BlockClass& of;
            BlockClass ofValue;
            ~Restore() {
                flag = value;
                of = ofValue;
            }
        } restore{normalMapEntries_, outer, mapEntryOf_, entryOf};
        const ChannelParent outerParent = channelParent_;
        channelParent_ = {};
        if (c == BlockClass::Texture || c == BlockClass::Object)
            channelParent_ = {&elems, c == BlockClass::Texture, Name(keyword) == "object"};
        struct RestoreParent {
            ChannelParent& parent;
            ChannelParent value;
            ~RestoreParent() { parent = value; }
        } restoreParent{channelParent_, outerParent};
        Expand(block.body, &elems);
    }
    if (channelParent_.elems && (entryOf == BlockClass::Texture || entryOf == BlockClass::Object) &&
        (c == BlockClass::Pigment || c == BlockClass::Finish || c == BlockClass::Normal))
        StartFromTextureChannel(c, channelParent_, elems, block.loc);
    if (normalMapEntry) return BuildNormalMapEntry(elems, block.loc);
    if (blobComponent) {
        Elem mark;
        mark.value = Value::String(kBlobComponentMark + Name(keyword));
        mark.loc = block.loc;
        elems.insert(elems.begin(), std::move(mark));
        return BuildObject(names_.Intern("blob"), elems, block.loc);
    }
    // object { O c1, c2 } right inside a pigment (or a pattern, texture or normal) is the
    // object pattern.
    if (c == BlockClass::Object &&
        (entryOf == BlockClass::Pigment || entryOf == BlockClass::PigmentPattern ||
         entryOf == BlockClass::Texture || entryOf == BlockClass::Normal) &&
        Name(keyword) == "object")
        return BuildObjectPattern(elems, block.loc, entryOf);
    switch (c) {
        case BlockClass::Pigment:
            return BuildPigment(elems, block.loc);
        case BlockClass::ColorMap:
            return BuildColorMap(elems, block.loc);
        case BlockClass::PigmentMap:
            return BuildBlendMap(elems, block.loc, false);
        case BlockClass::TextureMap:
            return BuildBlendMap(elems, block.loc, true);
        case BlockClass::Tiles:
            return BuildTiles(elems, block.loc);
        case BlockClass::InteriorTexture: {
            Value v = BuildTexture(elems, block.loc);
            v.kind = ValueKind::InteriorTexture;
            return v;
        }
        case BlockClass::Material:
            return BuildMaterial(elems, block.loc);
        case BlockClass::PigmentPattern: {
            Value v = BuildPigment(elems, block.loc);
            v.kind = ValueKind::PigmentPattern;
            return v;
        }
        case BlockClass::Warp:
            return BuildWarp(elems, block.loc);
        case BlockClass::ClipBound:
            return BuildClipBound(keyword, elems, block.loc);
        case BlockClass::MapEntry:
            if (entryOf == BlockClass::PigmentMap || entryOf == BlockClass::TextureMap)
                return BuildMapEntry(elems, block.loc, entryOf == BlockClass::TextureMap);
            return BuildList(elems, block.loc);  // [value colour]: its values, in order
        case BlockClass::Finish:
            return BuildFinish(elems, block.loc);
        case BlockClass::Normal: {
            // A block nsc ignores inside (warned) may have been its pattern.
            bool dropped = false;
            for (const ItemPtr& item : block.body)
                if (item && item->kind == Item::Kind::Block &&
                    ClassifyBlock(item->sym) == BlockClass::Ignored)
                    dropped = true;
            return BuildNormal(elems, block.loc, dropped);
        }
        case BlockClass::SlopeMap:
            return BuildSlopeMap(elems, block.loc);
        case BlockClass::NormalMap:
            return BuildNormalMap(elems, block.loc);
        case BlockClass::Texture:
            return BuildTexture(elems, block.loc);
        case BlockClass::Interior:
            return BuildInterior(elems, block.loc);
        case BlockClass::Camera:
            return BuildCamera(elems, block.loc);
        case BlockClass::Transform:
            return BuildTransform(elems, block.loc);
        case BlockClass::GlobalSettings:
            BuildGlobalSettings(elems, block.loc);
            return Value{};
        case BlockClass::Background:
            BuildBackground(elems, block.loc);
            return Value{};
        case BlockClass::SkySphere:
            return BuildSkySphere(elems, block.loc);
        case BlockClass::Fog:
            return BuildFog(elems, block.loc);
        case BlockClass::Rainbow:
            return BuildRainbow(elems, block.loc);
        case BlockClass::ImageBlock:
            return BuildImageBlock(keyword, elems, block.loc);
        case BlockClass::List:
            return BuildList(elems, block.loc);
        case BlockClass::Spline:
            return BuildSpline(elems, block.loc);
        case BlockClass::TrimPart:
            return BuildTrimBlock(*this, Name(keyword), elems, block.loc);
        case BlockClass::LightPart:
            // `looks_like { OBJECT modifiers }` reads as `object { OBJECT modifiers }`, with
            // what the modifiers moved kept apart (lang/build/lights.cpp).
            return BuildLightPart(elems, block.loc);
        default:
            return BuildObject(keyword, elems, block.loc);
    }
}

// The identifiers of a block nsc does not run count as used: `height_field { png Image }` uses
// Image even where nsc draws no height field, so "declared but never used" must not be said.
void Evaluator::MarkUsed(const ItemList& items) {
    for (const ItemPtr& item : items) {
        if (!item) continue;
        if (item->expr) MarkUsed(*item->expr);
        for (const ExprPtr& e : item->exprs)
            if (e) MarkUsed(*e);
        MarkUsed(item->body);
    }
}

void Evaluator::MarkUsed(const Expr& e) {
    if (e.kind == Expr::Kind::Ident || e.kind == Expr::Kind::Call) Lookup(e.sym);
    for (const ExprPtr& a : e.args)
        if (a) MarkUsed(*a);
    if (e.extra) {
        for (const auto& m : e.extra->mods) MarkUsed(*m.second);
        if (e.extra->block) MarkUsed(e.extra->block->body);
        MarkUsed(e.extra->items);
        if (e.extra->init) MarkUsed(*e.extra->init);
    }
}

Value Evaluator::BuildList(std::vector<Elem>& elems, SourceLoc loc) {
    auto arr = std::make_shared<ArrayValue>();
    arr->isList = true;
    for (Elem& el : elems) {
        if (el.isKeyword) {
            const std::string& kw = Name(el.sym);
            // The modifiers of reflection { } and irid { } stay in the list as marked words
            // for the finish to read (lang/build/finish.cpp).
            if (IsListModifier(kw)) {
                arr->elems.push_back(Value::String(kListModifierMark + kw));
                continue;
            }
            Fail(el.loc, "unexpected keyword '" + kw + "' in a list");
        }
        arr->elems.push_back(el.value);
    }
    arr->dims.push_back(static_cast<std::int64_t>(arr->elems.size()));
    Value v;
    v.kind = ValueKind::Array;
    v.ref = std::move(arr);
    return v;
}

}  // namespace nsc::lang
