// The object builder: `object`, `light_source`, CSG and every shape of the shape table, then the
// modifiers every object takes, in POV-Ray's order; and the object tree flattened into the
// scene description.
#include <algorithm>
#include <memory>
#include <string>

#include "lang/build/builders.h"
#include "lang/build/geometry_limits.h"
#include "lang/build/lights.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

// `object { O ... }`: a copy of O, which the modifiers then change.
void CopyObject(Evaluator& ev, BlockReader& r, SourceLoc loc, ObjNode& node) {
    if (!r.PeekValue(ValueKind::Object))
        ev.Fail(r.HereLoc(), "object { ... } must start with an object or object identifier");
    const ObjNode& original = r.Next().value.Obj();
    ev.CheckCopy(loc, original);
    node = original;
}

void ReadLightSource(Evaluator& ev, BlockReader& r, ObjNode& node) {
    if (r.PeekValue(ValueKind::Object) && r.Peek().value.Obj().isLight) {
        // `light_source { L translate ... }`: a copy of the declared light L, as in POV-Ray.
        const scene::SourceRef source = node.obj.source;
        node = r.Next().value.Obj();
        node.light.source = source;
        return;
    }
    node.isLight = true;
    node.light.source = node.obj.source;
    node.light.position =
        ReadCheckedPoint(ev, r, "the light position", "light_source: ", "the light position");
    node.light.color = r.NextColor("the light colour");
}

void ReadCsg(Evaluator& ev, const std::string& kw, BlockReader& r, SourceLoc loc, ObjNode& node) {
    scene::Csg csg;
    csg.op = kw == "union"          ? scene::Csg::Op::Union
             : kw == "merge"        ? scene::Csg::Op::Merge
             : kw == "intersection" ? scene::Csg::Op::Intersection
                                    : scene::Csg::Op::Difference;
    while (r.PeekValue(ValueKind::Object)) {
        const ObjNode& child = r.Next().value.Obj();
        ev.CheckCopy(loc, child);
        if (child.depth >= kMaxCsgDepth)
            ev.Fail(loc, kw + ": CSG nested more than " + std::to_string(kMaxCsgDepth) +
                             " levels deep (the renderer walks CSG recursively)");
        node.depth = std::max(node.depth, child.depth + 1);
        node.parts += child.parts;
        node.children.push_back(child);
    }
    // As POV-Ray, an empty CSG (a loop that placed nothing) is allowed and draws nothing.
    if (node.children.empty() && !ev.placeholderObject_)
        ev.Warn(loc, kw + ": holds no object and draws nothing");
    --ev.objectCount_;
    node.obj.shape = std::move(csg);
}

// A pigment, finish or normal given to an object that has no texture of its own starts one from
// the #default texture in force here, as POV-Ray's parser copies it then (an object declared
// earlier carries the default of its declaration until it is placed or given a texture).
void TextureFromDefault(Evaluator& ev, ObjNode& node) {
    if (!node.textured && !node.inheritsTexture) node.obj.texture = ev.defaultTexture_;
}

// A texture, pigment, normal, finish or interior value among the modifiers.
void ReadMaterialValue(Evaluator& ev, BlockReader& r, ObjNode& node, bool isCsg) {
    const Value& v = r.Peek().value;
    bool textureChange = true;
    if (node.isLight) {
        r.Unexpected();
    } else if (v.kind == ValueKind::Texture) {
        // A second texture on an object is a layer on top of the first (POV-Ray's
        // Link_Textures), also over the texture of the object it copies.
        const scene::Texture& t = *std::get<std::shared_ptr<const scene::Texture>>(v.ref);
        if (node.textured && !node.inheritsTexture)
            LayerTexture(ev, r.Peek().loc, node.obj.texture, t);
        else
            node.obj.texture = t;
    } else if (v.kind == ValueKind::InteriorTexture) {
        node.obj.interiorTexture = std::get<std::shared_ptr<const scene::Texture>>(v.ref);
    } else if (v.kind == ValueKind::Material) {
        // material { }: what it gives replaces the object's (a texture its texture, no layer).
        const MaterialValue& mv = *std::get<std::shared_ptr<const MaterialValue>>(v.ref);
        if (mv.texture) node.obj.texture = *mv.texture;
        if (mv.interiorTexture) node.obj.interiorTexture = mv.interiorTexture;
        if (mv.interior) {
            node.obj.interior = *mv.interior;
            node.hasInterior = true;
        }
        textureChange = mv.texture || mv.interiorTexture;
    } else if ((v.kind == ValueKind::Pigment || v.kind == ValueKind::Finish ||
                v.kind == ValueKind::Normal) &&
               node.textured && !node.obj.texture.textureMap.empty()) {
        // A pigment, finish or normal of the object changes its top texture layer.
        ev.Fail(r.Peek().loc,
                "a pigment, normal or finish over a pattern of textures (texture_map or a "
                "block pattern of textures) (POV-Ray: \"Cannot layer over a patterned "
                "texture.\")");
    } else if (v.kind == ValueKind::Pigment) {
        TextureFromDefault(ev, node);
        node.obj.texture.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
    } else if (v.kind == ValueKind::Finish) {
        TextureFromDefault(ev, node);
        node.obj.texture.finish = *std::get<std::shared_ptr<const scene::Finish>>(v.ref);
    } else if (v.kind == ValueKind::Normal) {
        TextureFromDefault(ev, node);
        if (const auto& n = std::get<std::shared_ptr<const scene::Normal>>(v.ref))
            node.obj.texture.normal = *n;  // one nsc does not draw (warned) changes nothing
    } else if (v.kind == ValueKind::Interior) {
        node.obj.interior = *std::get<std::shared_ptr<const scene::Interior>>(v.ref);
        node.hasInterior = true;
        textureChange = false;
    } else {
        r.Unexpected();
    }
    r.Next();
    if (textureChange) {
        node.textured = true;
        node.inheritsTexture = false;
        if (isCsg) PropagateTexture(node);
    }
}

void SetHollow(ObjNode& node, bool hollow) {
    node.obj.hollow = hollow;
    for (ObjNode& c : node.children) SetHollow(c, hollow);
}

// A CSG's uv_mapping reaches every part, those with textures of their own too (POV-Ray maps
// a textured sphere in a uv_mapping union by its (u, v)).
void SetUvMapping(ObjNode& node) {
    node.obj.uvMapping = true;
    for (ObjNode& c : node.children) SetUvMapping(c);
}

// An object's own modifier keyword (`inverse`, `no_shadow`, ...); false if `mod` is none.
bool ReadObjectFlag(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node) {
    if (mod == "inverse") {
        r.Next();
        node.obj.inverse = !node.obj.inverse;
        return true;
    }
    if (mod == "no_shadow") {
        r.Next();
        node.obj.noShadow = true;
        return true;
    }
    if (mod == "hollow") {
        // hollow [on|off]: fog fills the object (docs/textures.md). A CSG's hollow goes to
        // its parts, as POV-Ray's Set_CSG_Children_Flag hands it down.
        r.Next();
        const bool hollow = r.PeekNumeric() ? r.NextFloat("the hollow flag") != 0.0 : true;
        SetHollow(node, hollow);
        return true;
    }
    if (mod == "uv_vectors") {
        // A triangle's texture coordinates, `uv_vectors UV1, UV2, UV3`: read, not used yet.
        const SourceLoc at = r.Next().loc;
        ev.Unsupported(at, mod, "'uv_vectors' is not supported by nsc and is ignored");
        for (int i = 0; i < 3 && r.PeekNumeric(); ++i) r.Next();
        return true;
    }
    if (mod == "uv_mapping") {
        const SourceLoc at = r.Next().loc;
        // POV-Ray's rule: a texture given before would already have moved with the object.
        if (node.textured) ev.Fail(at, "uv_mapping must be specified before texture");
        SetUvMapping(node);
        return true;
    }
    return SkipIgnored(ev, r,
                       {"no_radiosity", "sturm", "split_union", "cutaway_textures", "hierarchy"});
}

// Object modifiers, in order: each transform also moves any texture already given.
void ReadModifiers(Evaluator& ev, const std::string& kw, BlockReader& r, ObjNode& node) {
    const bool isCsg = std::holds_alternative<scene::Csg>(node.obj.shape) && !node.isLight;
    while (!r.AtEnd()) {
        glm::dmat4 m;
        Elem& el = r.Peek();
        const SourceLoc transformAt = el.loc;
        const bool namedTransform = el.isKeyword;
        const Sym transformSym = el.sym;
        if (ReadTransform(ev, r, m)) {
            ApplyTransform(node, m, false);
            static const std::string kTransformValue = "transform";  // a declared transform
            CheckPlaced(ev, node, transformAt, kw,
                        namedTransform ? ev.Name(transformSym) : kTransformValue);
            continue;
        }
        if (!el.isKeyword && el.value.kind == ValueKind::ClipBound) {
            ApplyClipBound(ev, r.Next(), node);
            continue;
        }
        if (!el.isKeyword) {
            ReadMaterialValue(ev, r, node, isCsg);
            continue;
        }
        const std::string& mod = ev.Name(el.sym);
        if (node.isLight ? ReadLightModifier(ev, r, mod, node)
                         : ReadDrawFlag(ev, r, mod, node) || ReadObjectFlag(ev, r, mod, node))
            continue;
        r.Unexpected();
    }
}

}  // namespace

Value Evaluator::BuildObject(Sym keyword, std::vector<Elem>& elems, SourceLoc loc) {
    const std::string& kw = Name(keyword);
    const ShapeKind* shapeKind = FindShapeKind(kw);
    BlockReader r(*this, elems, loc, kw == "light_source" ? "light_source" : "object",
                  shapeKind && ShapeReadsFunctions(kw));
    auto node = std::make_shared<ObjNode>();
    node->obj.texture = defaultTexture_;  // the #default texture, until the object gives its own
    node->obj.source =
        scene::SourceRef{loc.file >= 0 ? sources_.File(loc.file).name : "", loc.line, loc.column};
    if (++objectCount_ > options_.limits.maxObjects)
        Fail(loc, "more than " + std::to_string(options_.limits.maxObjects) +
                      " objects (Limits::maxObjects)");
    if (kw == "object")
        CopyObject(*this, r, loc, *node);
    else if (kw == "light_source")
        ReadLightSource(*this, r, *node);
    else if (const ShapeKind* shape = shapeKind) {
        node->obj.shape = shape->build(*this, r, loc);
        // POV-Ray turns every text object by <0.001, 0.001, 0.001> degrees before its
        // modifiers ("to fix cracks in text that lies along an axis"): its bounding box, and so
        // min_extent and max_extent, show it, and the glyphs are where POV-Ray draws them.
        if (std::holds_alternative<scene::Text>(node->obj.shape))
            node->obj.worldFromObject = PovRotation(glm::dvec3(0.001));
    } else
        ReadCsg(*this, kw, r, loc, *node);
    ReadModifiers(*this, kw, r, *node);
    if (node->isLight) CheckLight(*this, loc, node->light);
    Value v;
    v.kind = ValueKind::Object;
    v.ref = std::shared_ptr<const ObjNode>(std::move(node));
    return v;
}

// A texture change on a CSG reaches every child that has no texture of its own.
void PropagateTexture(ObjNode& node) {
    for (ObjNode& c : node.children) {
        if (c.textured) continue;
        c.obj.texture = node.obj.texture;
        c.obj.interiorTexture = node.obj.interiorTexture;
        c.inheritsTexture = true;
        PropagateTexture(c);
    }
}

namespace {

// `inherited`: the interior of the nearest CSG above that has one (null: none), which a part
// without its own takes. `placed`: the #default texture where the object is placed, which every
// part that was given no texture and inherits none takes (null: keep the one it was built with).
// `parent`: the CSG above (null: none), whose no_image and no_reflection its parts take, as
// POV-Ray's Post_Process hands them down.
void FlattenObjectTree(const ObjNode& node, const scene::Interior* inherited,
                       const scene::Texture* placed, const scene::Object* parent,
                       scene::Object& out) {
    out = node.obj;
    if (!node.hasInterior && inherited) out.interior = *inherited;
    if (placed && !node.textured && !node.inheritsTexture) out.texture = *placed;
    if (parent) {
        out.noImage = out.noImage || parent->noImage;
        out.noReflection = out.noReflection || parent->noReflection;
    }
    if (auto* csg = std::get_if<scene::Csg>(&out.shape)) {
        const scene::Interior* below = node.hasInterior || inherited ? &out.interior : nullptr;
        csg->children.clear();
        for (const ObjNode& c : node.children) {
            if (c.isLight) continue;
            scene::Object child;
            FlattenObjectTree(c, below, placed, &out, child);
            csg->children.push_back(std::move(child));
        }
    }
}

}  // namespace

void FlattenObject(const ObjNode& node, scene::Object& out) {
    FlattenObjectTree(node, nullptr, nullptr, nullptr, out);
}

void PlaceObject(const ObjNode& node, const scene::Texture& defaultTexture, scene::Object& out) {
    FlattenObjectTree(node, nullptr, &defaultTexture, nullptr, out);
}

void CollectLights(const ObjNode& node, scene::Description& out) {
    for (const ObjNode& c : node.children) {
        if (c.isLight) EmitLight(c, out);
        CollectLights(c, out);
    }
}

}  // namespace nsc::lang
