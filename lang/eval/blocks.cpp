// Blocks: `keyword { ... }` classified once per keyword, expanded, and handed to its builder.
#include <set>
#include <string>

#include "lang/build/builders.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

bool Evaluator::IsIgnoredBlock(const std::string& kw) const {
    static const std::set<std::string> ignored = {
        "normal",
        "photons",
        "media",
        "radiosity",
        "fog",
        "sky_sphere",
        "rainbow",
        "bounded_by",
        "clipped_by",
        "looks_like",
        "subsurface",
        "interior_texture",
        "material",
        "pigment_map",
        "mm_per_unit",
        "texture_map",
        "normal_map",
        "slope_map",
        "density_map",
        "material_map",
        "image_map",
        "bump_map",
        "image_pattern",
        "density",
        "irid",
        "slope",
        "tiles",
        "pigment_pattern",
        "interior_texture",
        "tiling",
        "pavement",
        "function",
        "projected_through",
        "light_group",
    };
    return ignored.count(kw) > 0;
}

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
        : IsUnsupportedShape(kw)                    ? BlockClass::Unsupported
        : kw == "pigment"                           ? BlockClass::Pigment
        : (kw == "color_map" || kw == "colour_map") ? BlockClass::ColorMap
        : kw == "warp"                              ? BlockClass::Warp
        : kw == kMapEntry                           ? BlockClass::MapEntry
        : kw == "finish"                            ? BlockClass::Finish
        : kw == "texture"                           ? BlockClass::Texture
        : kw == "interior"                          ? BlockClass::Interior
        : kw == "camera"                            ? BlockClass::Camera
        : kw == "transform"                         ? BlockClass::Transform
        : kw == "global_settings"                   ? BlockClass::GlobalSettings
        : kw == "background"                        ? BlockClass::Background
        : (kw == "u_knots" || kw == "v_knots" || kw == "points" || kw == "reflection")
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
    Expand(block.body, &elems);
    switch (c) {
        case BlockClass::Pigment:
            return BuildPigment(elems, block.loc);
        case BlockClass::ColorMap:
            return BuildColorMap(elems, block.loc);
        case BlockClass::Warp:
            return BuildWarp(elems, block.loc);
        case BlockClass::MapEntry:
            return BuildList(elems, block.loc);  // [value colour]: its values, in order
        case BlockClass::Finish:
            return BuildFinish(elems, block.loc);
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
        case BlockClass::List:
            return BuildList(elems, block.loc);
        case BlockClass::Spline:
            return BuildSpline(elems, block.loc);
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
    bool skipValue = false;  ///< the value after an ignored keyword
    for (Elem& el : elems) {
        if (el.isKeyword) {
            const std::string& kw = Name(el.sym);
            if (kw == "metallic" || kw == "fresnel") continue;
            if (kw == "falloff" || kw == "exponent") {
                // reflection { min, max falloff F exponent E }: read, not drawn.
                Unsupported(
                    el.loc, "reflection " + kw,
                    "'" + kw + "' in reflection { } is not supported by nsc and is ignored");
                skipValue = true;
                continue;
            }
            Fail(el.loc, "unexpected keyword '" + kw + "' in a list");
        }
        if (skipValue) {
            skipValue = false;
            continue;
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
