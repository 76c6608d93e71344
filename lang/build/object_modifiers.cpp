// POV-Ray's object modifiers that change what is drawn: clipped_by { }, bounded_by { },
// no_image, no_reflection, double_illuminate; and what POV-Ray's parser does with bounds when
// it adds an object to the scene (Link_To_Frame). The renderer applies them
// (renderer/shapes/modified_primitive.h; docs/shapes.md, "Object modifiers").
#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

void FlattenObject(const ObjNode& node, scene::Object& out);  // build/objects.cpp

namespace {

void TransformSceneObject(scene::Object& o, const glm::dmat4& m) {
    o.worldFromObject = m * o.worldFromObject;
    if (auto* csg = std::get_if<scene::Csg>(&o.shape))
        for (scene::Object& c : csg->children) TransformSceneObject(c, m);
    TransformModifierObjects(o, m);
}

void SetDoubleIlluminate(ObjNode& node, bool on) {
    // POV-Ray's Set_CSG_Tree_Flag: the whole tree below a CSG takes the flag.
    node.obj.doubleIlluminate = on;
    for (ObjNode& c : node.children) SetDoubleIlluminate(c, on);
}

// A flag keyword's optional value (`no_image 0`): on unless it is given and not above 0, as
// POV-Ray's Bool_Flag(..., Allow_Float(1.0) > 0.0).
bool FlagValue(BlockReader& r, const char* what) {
    return r.PeekNumeric() ? r.NextFloat(what) > 0.0 : true;
}

}  // namespace

Value Evaluator::BuildClipBound(Sym keyword, std::vector<Elem>& elems, SourceLoc loc) {
    const std::string& kw = Name(keyword);
    const bool clip = kw == "clipped_by";
    BlockReader r(*this, elems, loc, clip ? "clipped_by" : "bounded_by");
    auto list = std::make_shared<ObjNode>();
    Value v;
    v.kind = ValueKind::ClipBound;
    v.n = clip ? 0 : 1;
    // `clipped_by { bounded_by }` and `bounded_by { clipped_by }`: the other list, shared.
    if (r.AcceptKeyword(clip ? "bounded_by" : "clipped_by")) {
        if (!r.AtEnd()) r.Unexpected();
        v.num[0] = 1;
        v.ref = std::shared_ptr<const ObjNode>(std::move(list));
        return v;
    }
    while (r.PeekValue(ValueKind::Object)) {
        const Elem& el = r.Next();
        const ObjNode& o = el.value.Obj();
        if (o.isLight) Fail(el.loc, kw + ": a light_source cannot clip or bound an object");
        CheckCopy(loc, o);
        list->children.push_back(o);
    }
    if (list->children.empty())
        Fail(r.HereLoc(), kw + ": expected an object (POV-Ray: \"object expected\")");
    // Transforms after the objects move them all (POV-Ray's Parse_Bound_Clip).
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (!ReadTransform(*this, r, m)) r.Unexpected();
        for (ObjNode& c : list->children) ApplyTransform(c, m, false);
    }
    v.ref = std::shared_ptr<const ObjNode>(std::move(list));
    return v;
}

void ApplyClipBound(Evaluator& ev, const Elem& el, ObjNode& node) {
    const Value& v = el.value;
    const bool clip = v.n == 0;
    std::vector<scene::Object>& mine = clip ? node.obj.clippedBy : node.obj.boundedBy;
    std::vector<scene::Object>& other = clip ? node.obj.boundedBy : node.obj.clippedBy;
    const char* kw = clip ? "clipped_by" : "bounded_by";
    if (node.isLight) ev.Fail(el.loc, std::string(kw) + " is not allowed on a light_source");
    if (v.num[0] != 0) {
        // POV-Ray's messages for linking the two lists.
        if (!mine.empty())
            ev.Fail(el.loc, clip ? "Cannot link bounds with previous clips."
                                 : "Cannot link clips with previous bounds.");
        mine = other;
        node.clipsLinked = true;
        return;
    }
    if (!mine.empty() && node.clipsLinked)
        ev.Fail(el.loc, clip ? "Cannot add clips after linking bounds and clips."
                             : "Cannot add bounds after linking bounds and clips.");
    for (const ObjNode& c : v.Obj().children) {
        scene::Object o;
        FlattenObject(c, o);
        mine.push_back(std::move(o));
    }
}

bool ReadDrawFlag(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node) {
    (void)ev;
    if (mod == "no_image") {
        r.Next();
        node.obj.noImage = FlagValue(r, "the no_image flag");
        return true;
    }
    if (mod == "no_reflection") {
        r.Next();
        node.obj.noReflection = FlagValue(r, "the no_reflection flag");
        return true;
    }
    if (mod == "double_illuminate") {
        r.Next();
        SetDoubleIlluminate(node, FlagValue(r, "the double_illuminate flag"));
        return true;
    }
    return false;
}

void TransformModifierObjects(scene::Object& o, const glm::dmat4& m) {
    for (scene::Object& c : o.clippedBy) TransformSceneObject(c, m);
    for (scene::Object& c : o.boundedBy) TransformSceneObject(c, m);
}

void LinkToFrame(scene::Object& o) {
    // POV-Ray keeps the bounding objects of CSG, poly (cubic, quartic), text and quadrics; of
    // every other shape it drops them as "unnecessary" (measured: the shape is then drawn
    // whole, also past a smaller bound). An unclipped, unbounded union is split into its
    // parts, each of which is linked in turn.
    auto* csg = std::get_if<scene::Csg>(&o.shape);
    const bool keeps = csg || std::holds_alternative<scene::Poly>(o.shape) ||
                       std::holds_alternative<scene::Text>(o.shape) ||
                       std::holds_alternative<scene::Quadric>(o.shape);
    if (!o.boundedBy.empty() && !keeps) o.boundedByDropped = true;
    if (csg && csg->op == scene::Csg::Op::Union && !o.inverse && o.clippedBy.empty() &&
        o.boundedBy.empty())
        for (scene::Object& c : csg->children) LinkToFrame(c);
}

}  // namespace nsc::lang
