// Transforms: translate, rotate, scale, matrix and transform blocks, and how they move objects,
// lights and the pattern space of textures.
#include <cmath>
#include <utility>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lang/build/builders.h"
#include "lang/build/transform_inverse.h"

namespace nsc::lang {

namespace {

// Rays reach an object, and textures their pattern space, through a transform's inverse: the
// matrix and its inverse must both be finite (a composition can overflow, or underflow to a
// singular matrix, even when each step is fine). Objects are held to the tighter magnitude
// limits in geometry_limits.cpp.
bool FiniteBothWays(const glm::dmat4& m) {
    if (glm::determinant(glm::dmat3(m)) == 0) return false;
    const glm::dmat4 inv = glm::inverse(m);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]) || !std::isfinite(inv[c][r])) return false;
    return true;
}

}  // namespace

// Reads translate/rotate/scale/matrix/transform if next; returns false otherwise.
bool ReadTransform(Evaluator& ev, BlockReader& r, glm::dmat4& m, glm::dmat4* inverse) {
    if (r.AtEnd()) return false;
    Elem& el = r.Peek();
    if (!el.isKeyword) {
        if (el.value.kind == ValueKind::Transform) {
            const auto& t = *std::get<std::shared_ptr<const TransformValue>>(r.Next().value.ref);
            m = t.matrix;
            if (inverse) *inverse = t.inverse;
            return true;
        }
        return false;
    }
    const std::string& kw = ev.Name(el.sym);
    const SourceLoc kwAt = el.loc;
    if (kw == "translate") {
        r.Next();
        m = glm::translate(glm::dmat4(1.0), r.NextVec3("the translate vector"));
    } else if (kw == "rotate") {
        r.Next();
        m = PovRotation(r.NextVec3("the rotate vector"));
    } else if (kw == "scale") {
        r.Next();
        SourceLoc at = r.HereLoc();
        glm::dvec3 s = r.NextVec3("the scale vector");
        for (int i = 0; i < 3; ++i) {
            if (s[i] == 0) {
                ev.Warn(at, "scale by 0 changed to 1 (as POV-Ray does)");
                s[i] = 1;
            }
            // A subnormal factor has no finite inverse: it could never be undone.
            if (!std::isfinite(1 / s[i])) {
                char text[32];
                std::snprintf(text, sizeof text, "%g", s[i]);
                ev.Fail(at, std::string("scale by ") + text + " cannot be undone: 1 / " + text +
                                " overflows a double");
            }
        }
        m = glm::scale(glm::dmat4(1.0), s);
    } else if (kw == "matrix") {
        r.Next();
        SourceLoc at = r.HereLoc();
        const Value& v = r.NextValue("the 12 matrix values");
        if (v.kind != ValueKind::Array || v.Arr()->elems.size() != 12)
            ev.Fail(at, "matrix needs a vector of exactly 12 floats");
        const auto& e = v.Arr()->elems;
        m = glm::dmat4(1.0);
        for (int c = 0; c < 4; ++c)
            for (int row = 0; row < 3; ++row)
                m[c][row] = e[static_cast<std::size_t>(c * 3 + row)].num[0];
        for (const Value& x : e)
            if (!std::isfinite(x.num[0])) ev.Fail(at, "matrix has a value that is not finite");
        if (std::fabs(glm::determinant(m)) < 1e-300) ev.Fail(at, "matrix is singular");
    } else if (kw == "transform") {
        r.Next();
        SourceLoc at = r.HereLoc();
        const Value& v = r.NextValue("a transform");
        if (v.kind != ValueKind::Transform)
            ev.Fail(at, std::string("transform expects a transform, got ") + KindName(v.kind));
        const auto& t = *std::get<std::shared_ptr<const TransformValue>>(v.ref);
        m = t.matrix;
        if (inverse) *inverse = t.inverse;
    } else {
        return false;
    }
    // Objects and lights are held to the tighter limits of shapes.cpp after each transform (its
    // messages name the object); elsewhere (pigments, textures, cameras, transform blocks) the
    // transform must at least be finite both ways: a uniform scale by 1e200 has a finite matrix
    // but its inverse, computed from 3x3 cofactors over the determinant, is not.
    const std::string_view what = r.What();
    if (what != "object" && what != "light_source" && !FiniteBothWays(m))
        ev.Fail(kwAt, std::string(what) + ": this " + kw +
                          " cannot be undone: its matrix or "
                          "its inverse overflows a double");
    if (inverse && kw != "transform") *inverse = PovInverse(m);
    return true;
}

void TransformTexture(scene::Texture& t, const glm::dmat4& m) {
    // A pattern of textures moves its pattern alone: its entries are evaluated at the
    // pattern-space point. A plain texture moves its pigment and every layer below.
    if (!t.textureMap.empty()) {
        t.patternFromWorld = t.patternFromWorld * PovInverse(m);
        return;
    }
    t.pigment.patternFromWorld = t.pigment.patternFromWorld * PovInverse(m);
    for (scene::Texture& layer : t.layersBelow) TransformTexture(layer, m);
    if (t.normal) t.normal->patternFromWorld = t.normal->patternFromWorld * PovInverse(m);
}

void ApplyTransform(ObjNode& node, const glm::dmat4& m, bool hasTexture) {
    node.obj.worldFromObject = m * node.obj.worldFromObject;
    // A uv_mapping pigment lies on the surface's (u, v): the object's transforms carry it with
    // the surface and do not move it in (u, v) (POV-Ray: a sphere of radius 1 scaled by 2 shows
    // the image as a sphere of radius 2 does).
    if (node.textured || node.inheritsTexture || hasTexture) {
        if (!node.obj.texture.pigment.uvMapping && !node.obj.uvMapping)
            TransformTexture(node.obj.texture, m);
        if (node.obj.interiorTexture) {
            scene::Texture inside = *node.obj.interiorTexture;
            TransformTexture(inside, m);
            node.obj.interiorTexture = std::make_shared<const scene::Texture>(std::move(inside));
        }
    }
    if (auto* mesh = std::get_if<scene::Mesh>(&node.obj.shape))
        for (scene::Texture& t : mesh->textures)
            if (!t.pigment.uvMapping && !node.obj.uvMapping) TransformTexture(t, m);
    if (node.isLight) {
        node.light.position = glm::dvec3(m * glm::dvec4(node.light.position, 1.0));
        node.light.pointAt = glm::dvec3(m * glm::dvec4(node.light.pointAt, 1.0));
        if (node.light.area) {
            // The grid's axes are directions: they turn and scale, they do not move.
            node.light.area->axis1 = glm::dvec3(m * glm::dvec4(node.light.area->axis1, 0.0));
            node.light.area->axis2 = glm::dvec3(m * glm::dvec4(node.light.area->axis2, 0.0));
        }
    }
    for (ObjNode& c : node.children) ApplyTransform(c, m, false);
    TransformModifierObjects(node.obj, m);
}

Value Evaluator::BuildTransform(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "transform");
    glm::dmat4 m(1.0), inv(1.0);
    bool inverted = false;
    while (!r.AtEnd()) {
        glm::dmat4 t, tInv;
        const SourceLoc at = r.HereLoc();
        if (ReadTransform(*this, r, t, &tInv)) {
            m = t * m;
            inv = inv * tInv;
        } else if (r.AcceptKeyword("inverse")) {
            inverted = true;
        } else {
            r.Unexpected();
        }
        if (!FiniteBothWays(m))
            Fail(at,
                 "transform: with this step the transform overflows a double (its matrix or "
                 "its inverse is no longer finite)");
    }
    // `inverse`, wherever it stands, inverts the whole block at its end, as POV-Ray does: each of
    // the matrix and its kept inverse by cofactors.
    if (inverted) {
        m = CofactorInverse(m);
        inv = CofactorInverse(inv);
    }
    Value v;
    v.kind = ValueKind::Transform;
    v.ref = std::make_shared<const TransformValue>(TransformValue{m, inv});
    return v;
}

}  // namespace nsc::lang
