// light_source's own modifiers, read as POV-Ray 3.7's Parse_Light_Source does: `spotlight`
// and `cylinder` set their kind's defaults, the cone keywords need one of them before, an
// area light's options only warn without area_light (docs/lights.md).
#include "lang/build/lights.h"

#include <glm/mat3x3.hpp>

#include <cctype>
#include <cmath>

#include <glm/matrix.hpp>

#include "lang/build/geometry_limits.h"

namespace nsc::lang {

void FlattenObject(const ObjNode& node, scene::Object& out);  // build/objects.cpp

namespace {

// The largest area light grid nsc traces: its points are traced for every lit point.
constexpr double kMaxAreaPoints = 1 << 20;

bool IsCone(const scene::Light& L) {
    return L.kind == scene::Light::Kind::Spot || L.kind == scene::Light::Kind::Cylinder;
}

// An optional boolean after a keyword (`media_attenuation on`); true when absent.
bool OptionalFlag(BlockReader& r, const char* what) {
    return r.PeekNumeric() ? r.NextFloat(what) > 0.0 : true;
}

// `looks_like { OBJECT }` or `projected_through { OBJECT }`: the object that follows.
void ReadLightPart(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node,
                   ObjNode::LightPart part) {
    const SourceLoc at = r.Next().loc;
    if (!r.PeekValue(ValueKind::Object) || r.Peek().value.Obj().isLight)
        ev.Fail(at, "light_source: " + mod + " { } must hold an object");
    for (const ObjNode& c : node.children)
        if (c.lightPart == part)
            ev.Fail(
                at,
                "light_source: only one " + mod + " is allowed per light (POV-Ray: \"Only one " +
                    (part == ObjNode::LightPart::LooksLike ? "looks_like" : "projected through") +
                    " allowed per light_source.\")");
    ObjNode child = r.Next().value.Obj();
    child.lightPart = part;
    if (part == ObjNode::LightPart::LooksLike) {
        // Drawn where the light is, casting no shadow: moved there beneath the block's own
        // modifiers (M T M^-1 after them is M after T), as POV-Ray moves it before them.
        glm::dmat4 to(1.0);
        to[3] = glm::dvec4(node.light.position, 1.0);
        const glm::dmat4& m = child.partModifiers;
        ApplyTransform(child, m * to * glm::inverse(m), false);
        child.obj.noShadow = true;
    }
    node.children.push_back(std::move(child));
}

}  // namespace

bool ReadLightModifier(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node) {
    scene::Light& L = node.light;
    const SourceLoc at = r.Peek().loc;
    auto needsCone = [&] {
        if (!IsCone(L))
            ev.Fail(at, "light_source: '" + mod +
                            "' needs a spotlight or cylinder light before it (POV-Ray: "
                            "\"Keyword '" +
                            mod + "' cannot be used with standard light source.\")");
    };
    auto shading = [&](double& field, const char* what) {
        r.Next();
        field = r.NextShadingFloat(what);
        return true;
    };
    if (mod == "spotlight" || mod == "cylinder") {
        r.Next();
        // Each sets its own defaults, whatever came before (POV-Ray).
        const bool spot = mod == "spotlight";
        L.kind = spot ? scene::Light::Kind::Spot : scene::Light::Kind::Cylinder;
        L.radius = spot ? 30 : 0.75;
        L.falloff = spot ? 45 : 1;
        L.tightness = 0;
        if (!spot) L.parallel = true;
        return true;
    }
    if (mod == "parallel") {
        r.Next();
        L.parallel = true;
        return true;
    }
    if (mod == "point_at") {
        if (!IsCone(L) && !L.parallel)
            ev.Fail(at,
                    "light_source: 'point_at' needs a spotlight, cylinder or parallel light "
                    "before it (POV-Ray: \"Keyword 'point_at' cannot be used with standard "
                    "light source.\")");
        r.Next();
        L.pointAt = ReadCheckedPoint(ev, r, "the point_at vector", "light_source: ", "point_at");
        return true;
    }
    if (mod == "radius" || mod == "falloff" || mod == "tightness") {
        needsCone();
        return shading(mod == "radius"    ? L.radius
                       : mod == "falloff" ? L.falloff
                                          : L.tightness,
                       mod == "radius"    ? "the light's radius"
                       : mod == "falloff" ? "the light's falloff"
                                          : "the light's tightness");
    }
    if (mod == "shadowless") {
        r.Next();
        L.shadowless = true;
        return true;
    }
    if (mod == "fade_distance") return shading(L.fadeDistance, "the fade_distance");
    if (mod == "fade_power") return shading(L.fadePower, "the fade_power");
    if (mod == "area_light") {
        r.Next();
        scene::AreaLight area = L.area.value_or(scene::AreaLight{});
        area.axis1 = r.NextVec3("the area light's first axis");
        area.axis2 = r.NextVec3("the area light's second axis");
        CheckPoint(ev, at, "light_source: ", "area_light axis", area.axis1);
        CheckPoint(ev, at, "light_source: ", "area_light axis", area.axis2);
        const double n1 = r.NextFloat("the area light's first size");
        const double n2 = r.NextFloat("the area light's second size");
        // POV-Ray truncates the sizes to integers.
        if (!(n1 >= 1 && n2 >= 1))
            ev.Fail(at,
                    "light_source: the area light's sizes must be at least 1 (POV-Ray: \"Area "
                    "size must be greater than zero.\")");
        if (!(n1 * n2 <= kMaxAreaPoints))
            ev.Fail(at, "light_source: an area light of " + std::to_string(n1 * n2) +
                            " points; nsc traces at most " +
                            std::to_string(static_cast<long>(kMaxAreaPoints)));
        area.size1 = static_cast<int>(n1);
        area.size2 = static_cast<int>(n2);
        L.area = area;
        return true;
    }
    if (mod == "jitter" || mod == "orient" || mod == "circular" || mod == "area_illumination") {
        r.Next();
        const bool on = mod == "area_illumination" ? OptionalFlag(r, "area_illumination") : true;
        if (!L.area || L.area->size1 == 0) {
            // POV-Ray keeps them for a later area_light; only orient, circular and
            // area_illumination say so.
            if (mod != "jitter") {
                std::string name = mod;
                name[0] = static_cast<char>(std::toupper(name[0]));
                ev.Warn(at, "'" + mod + "' only affects an area_light (POV-Ray: \"" + name +
                                " only affects area_light\")");
            }
            if (!L.area) {
                L.area = scene::AreaLight{};
                L.area->size1 = 0;  // not an area light until area_light gives the grid
            }
        }
        if (mod == "jitter") L.area->jitter = true;
        if (mod == "orient") L.area->orient = true;
        if (mod == "circular") L.area->circular = true;
        if (mod == "area_illumination") L.area->fullIllumination = on;
        return true;
    }
    if (mod == "adaptive") {
        r.Next();
        const double level = r.NextFloat("the adaptive level");
        if (!(level >= -1e9 && level <= 1e9)) ev.Fail(at, "light_source: adaptive out of range");
        if (!L.area) {
            L.area = scene::AreaLight{};
            L.area->size1 = 0;
        }
        L.area->adaptive = static_cast<int>(level);
        return true;
    }
    if (mod == "media_interaction" || mod == "media_attenuation") {
        r.Next();
        const bool on = OptionalFlag(r, mod.c_str());
        (mod == "media_interaction" ? L.mediaInteraction : L.mediaAttenuation) = on;
        ev.Unsupported(at, mod, "'" + mod + "' is read but changes nothing: nsc has no media yet");
        return true;
    }
    if (mod == "looks_like") {
        ReadLightPart(ev, r, mod, node, ObjNode::LightPart::LooksLike);
        return true;
    }
    if (mod == "projected_through") {
        ReadLightPart(ev, r, mod, node, ObjNode::LightPart::ProjectedThrough);
        return true;
    }
    return false;
}

Value Evaluator::BuildLightPart(std::vector<Elem>& elems, SourceLoc loc) {
    // POV-Ray moves a looks_like object to the light before the block's own modifiers: the
    // transform they compose is kept, for the move to be put beneath them.
    const bool first = !elems.empty() && !elems[0].isKeyword &&
                       elems[0].value.kind == ValueKind::Object && !elems[0].value.Obj().isLight;
    const glm::dmat4 before = first ? elems[0].value.Obj().obj.worldFromObject : glm::dmat4(1.0);
    Value v = BuildObject(names_.Intern("object"), elems, loc);
    auto node = std::make_shared<ObjNode>(v.Obj());
    if (std::abs(glm::determinant(before)) > 0)
        node->partModifiers = node->obj.worldFromObject * glm::inverse(before);
    v.ref = std::shared_ptr<const ObjNode>(std::move(node));
    return v;
}

void CheckLight(Evaluator& ev, SourceLoc loc, const scene::Light& light) {
    if (light.area && light.area->circular && light.area->size1 > 0 &&
        (light.area->size1 <= 1 || light.area->size2 <= 1))
        ev.Fail(loc,
                "light_source: a circular area light needs more than 1 point on each axis "
                "(POV-Ray: \"Circular area light must have more than 1 point per axis\")");
}

void EmitLight(const ObjNode& node, scene::Description& scene) {
    scene::Light light = node.light;
    // Options given without area_light leave a point light.
    if (light.area && light.area->size1 == 0) light.area.reset();
    for (const ObjNode& c : node.children) {
        if (c.lightPart == ObjNode::LightPart::None) continue;
        scene::Object obj;
        FlattenObject(c, obj);
        if (c.lightPart == ObjNode::LightPart::LooksLike)
            scene.objects.push_back(std::move(obj));
        else
            light.projectedThrough = std::make_shared<const scene::Object>(std::move(obj));
    }
    scene.lights.push_back(std::move(light));
}

}  // namespace nsc::lang
