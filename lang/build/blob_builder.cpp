// blob { threshold T  sphere { C, R, [strength] S ... }  cylinder { B, A, R, [strength] S ... }
// component S, R, C  [sturm] [hierarchy] }: POV-Ray's blob, its components in the order given.
#include <string>
#include <variant>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

using Component = scene::Blob::Component;

// POV-Ray's EPSILON: a cylinder component shorter than this has no axis.
constexpr double kEpsilon = 1e-10;

// The strength after the radius: `strength` is optional before it.
double ReadStrength(Evaluator& ev, BlockReader& r, const char* what) {
    r.AcceptKeyword("strength");
    return ReadCheckedFloat(ev, r, "the component's strength",
                            (std::string(what) + ": the strength").c_str());
}

// A sphere { } or cylinder { } block inside a blob, read as a blob of that one component; its
// transforms and texture are the object modifiers that follow (objects.cpp).
scene::Blob ReadComponentBlock(Evaluator& ev, BlockReader& r, SourceLoc loc,
                               const std::string& keyword) {
    scene::Blob b;
    Component c;
    if (keyword == "sphere") {
        c.kind = Component::Kind::Sphere;
        c.center = ReadCheckedPoint(ev, r, "the component's centre", "blob sphere: ", "the centre");
        c.radius = ReadCheckedFloat(ev, r, "the component's radius", "blob sphere: the radius");
        c.strength = ReadStrength(ev, r, "blob sphere");
    } else {
        c.kind = Component::Kind::Cylinder;
        c.center = ReadCheckedPoint(ev, r, "the cylinder's base point",
                                    "blob cylinder: ", "the base point");
        c.apex =
            ReadCheckedPoint(ev, r, "the cylinder's cap point", "blob cylinder: ", "the cap point");
        c.radius = ReadCheckedFloat(ev, r, "the component's radius", "blob cylinder: the radius");
        c.strength = ReadStrength(ev, r, "blob cylinder");
        if (glm::length(c.apex - c.center) < kEpsilon)
            ev.Fail(loc, "blob: degenerate cylindrical component (its two points are the same)");
    }
    b.components.push_back(c);
    return b;
}

// A component block's object: its components placed by its transforms. Its texture is not
// drawn (POV-Ray mixes the components' textures; nsc uses the blob's).
void AddComponents(Evaluator& ev, SourceLoc at, const ObjNode& node, scene::Blob& b) {
    const auto* part = std::get_if<scene::Blob>(&node.obj.shape);
    if (!part)
        ev.Fail(at, "blob: expected a sphere { }, cylinder { } or component, got another object");
    if (node.textured)
        ev.Unsupported(at, "blob component texture",
                       "a blob component's own texture is not supported by nsc: the blob's "
                       "texture is used");
    for (Component c : part->components) {
        c.blobFromComponent = node.obj.worldFromObject * c.blobFromComponent;
        b.components.push_back(c);
    }
}

}  // namespace

scene::Shape BuildBlob(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    if (r.PeekValue(ValueKind::String)) {
        const std::string& mark = r.Peek().value.Str();
        const std::string prefix = kBlobComponentMark;
        if (mark.rfind(prefix, 0) == 0) {
            r.Next();
            return ReadComponentBlock(ev, r, loc, mark.substr(prefix.size()));
        }
    }
    scene::Blob b;
    for (;;) {
        const SourceLoc at = r.HereLoc();
        if (r.AcceptKeyword("threshold")) {
            b.threshold = ReadCheckedFloat(ev, r, "the threshold", "blob: the threshold");
        } else if (r.AcceptKeyword("component")) {
            // The old syntax: strength, radius, centre.
            Component c;
            c.strength =
                ReadCheckedFloat(ev, r, "the component's strength", "blob component: the strength");
            c.radius =
                ReadCheckedFloat(ev, r, "the component's radius", "blob component: the radius");
            c.center =
                ReadCheckedPoint(ev, r, "the component's centre", "blob component: ", "the centre");
            b.components.push_back(c);
        } else if (r.AcceptKeyword("sturm")) {
            b.sturm = r.PeekNumeric() ? r.NextFloat("the sturm flag") != 0.0 : true;
        } else if (r.AcceptKeyword("hierarchy")) {
            // POV-Ray's bounding spheres over the components: a speed-up nsc does not need.
            if (r.PeekNumeric()) r.Next();
        } else if (r.PeekValue(ValueKind::Object)) {
            AddComponents(ev, at, r.Peek().value.Obj(), b);
            r.Next();
        } else {
            break;
        }
    }
    if (b.components.empty()) ev.Fail(loc, "blob: needs at least one component");
    return b;
}

}  // namespace nsc::lang
