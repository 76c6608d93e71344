// The atmosphere blocks: sky_sphere, fog and rainbow, read as POV-Ray 3.7's Parse_Skysphere,
// Parse_Fog and Parse_Rainbow read them (the same keywords, defaults, warnings and errors), into
// the resolved data of scene::SkySphere, scene::Fog and scene::Rainbow. A block gives a value:
// at top level it joins the scene (AddAtmosphere), declared it can start another block
// (`sky_sphere { Sky rotate y*30 }`).
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr double kPi = 3.1415926535897932384626;

template <class T>
const T& Held(const Value& v) {
    return *std::get<std::shared_ptr<const T>>(v.ref);
}

}  // namespace

Value Evaluator::BuildSkySphere(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "sky_sphere");
    scene::SkySphere sky;
    if (r.PeekValue(ValueKind::SkySphere)) sky = Held<scene::SkySphere>(r.Next().value);
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(*this, r, m)) {
            // The transforms compose whatever their place among the pigments: POV-Ray keeps one
            // transform for the whole sky and maps the ray direction by its inverse.
            sky.skyFromWorld = sky.skyFromWorld * glm::inverse(m);
        } else if (r.PeekValue(ValueKind::Pigment)) {
            sky.pigments.push_back(Held<scene::Pigment>(r.Next().value));
        } else if (r.AcceptKeyword("emission")) {
            sky.emission = r.NextColor("the emission colour");
        } else {
            r.Unexpected();
        }
    }
    if (sky.pigments.empty())
        Fail(loc, "sky_sphere: no pigment (POV-Ray: \"Empty sky_sphere statement.\")");
    Value v;
    v.kind = ValueKind::SkySphere;
    v.ref = std::make_shared<const scene::SkySphere>(std::move(sky));
    return v;
}

Value Evaluator::BuildFog(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "fog");
    scene::Fog fog;
    if (r.PeekValue(ValueKind::Fog)) fog = Held<scene::Fog>(r.Next().value);
    while (!r.AtEnd()) {
        const SourceLoc at = r.HereLoc();
        glm::dmat4 m;
        if (r.PeekValue(ValueKind::Color)) {
            fog.color = r.NextColor("the fog colour");
        } else if (r.PeekValue(ValueKind::Float)) {
            Warn(at, "fog: should use the distance keyword (as POV-Ray warns)");
            fog.distance = r.NextFloat("the fog distance");
        } else if (r.AcceptKeyword("distance")) {
            fog.distance = r.NextFloat("the fog distance");
        } else if (r.AcceptKeyword("fog_type")) {
            const double type = r.NextFloat("the fog type");
            if (!(std::fabs(type) < 2147483647.0))
                Fail(at, "fog: fog_type " + Num(type) + " is not a fog type (1 or 2)");
            fog.type = static_cast<int>(type);
            if (fog.type < 1 || fog.type > 2)
                Warn(at, "fog: unknown fog type " + std::to_string(fog.type) +
                             " (POV-Ray: \"Unknown fog type.\"), drawn as constant fog");
        } else if (r.AcceptKeyword("fog_alt")) {
            fog.altitude = r.NextFloat("fog_alt");
        } else if (r.AcceptKeyword("fog_offset")) {
            fog.offset = r.NextFloat("fog_offset");
        } else if (r.AcceptKeyword("turb_depth")) {
            fog.turbDepth = r.NextFloat("turb_depth");
        } else if (r.AcceptKeyword("up")) {
            fog.up = r.NextVec3("the fog's up vector");
        } else if (r.AcceptKeyword("turbulence")) {
            fog.turbulent = true;
            fog.turbulence = r.NextVec3("the turbulence vector");
        } else if (r.AcceptKeyword("octaves")) {
            fog.turbulent = true;
            // POV-Ray truncates, then keeps 1 to 10.
            const double n = r.NextFloat("octaves");
            fog.octaves = n < 1 ? 1 : n > 10 ? 10 : static_cast<int>(n);
        } else if (r.AcceptKeyword("omega")) {
            fog.turbulent = true;
            fog.omega = r.NextFloat("omega");
        } else if (r.AcceptKeyword("lambda")) {
            fog.turbulent = true;
            fog.lambda = r.NextFloat("lambda");
        } else if (r.AcceptKeyword("translate")) {
            r.NextVec3("the translate vector");
            Warn(at,
                 "fog: a fog's up vector can't be translated (the translation is ignored, "
                 "as POV-Ray does)");
        } else if (ReadTransform(*this, r, m)) {
            // Only the up vector turns: it is a direction.
            fog.up = glm::dmat3(m) * fog.up;
        } else {
            r.Unexpected();
        }
    }
    const double upLength = glm::length(fog.up);
    if (upLength > 0 && std::isfinite(upLength)) fog.up /= upLength;
    if (fog.type == 2 && std::fabs(fog.distance) > kEpsilon) {
        // POV-Ray divides by these and draws the fog black (NaN): say why instead.
        if (fog.altitude == 0)
            Fail(loc, "fog: ground fog (fog_type 2) needs a fog_alt other than 0");
        if (!(upLength > 0 && std::isfinite(upLength)))
            Fail(loc, "fog: ground fog (fog_type 2) needs an up vector that is not zero");
    }
    Value v;
    v.kind = ValueKind::Fog;
    v.ref = std::make_shared<const scene::Fog>(fog);
    return v;
}

Value Evaluator::BuildRainbow(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "rainbow");
    scene::Rainbow rb;
    // Until the block is resolved below, the vectors are as given, the angles in degrees (the
    // arc and falloff angles already halved into radians, as POV-Ray reads them). A declared
    // rainbow is resolved already and is resolved once more, as POV-Ray's copy is.
    bool falloffGiven = false, arcGiven = false;
    if (r.PeekValue(ValueKind::Rainbow))
        rb = Held<scene::Rainbow>(r.Next().value);
    else
        rb.antisolar = glm::dvec3(0.0);  // POV-Ray's Create_Rainbow: none until one is given
    auto halfAngle = [&](const char* what) {
        const SourceLoc at = r.HereLoc();
        const double a = r.NextFloat(what);
        if (a < 0.0 || a > 360.0)
            Fail(at, std::string("rainbow: ") + what + " " + Num(a) +
                         " is out of range (POV-Ray: \"Illegal " + what +
                         " in rainbow (Use value from 0 to 360 degrees).\")");
        return a * (kPi / 360.0);
    };
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("angle")) {
            rb.angle = r.NextFloat("the rainbow angle");
        } else if (r.AcceptKeyword("direction")) {
            rb.antisolar = r.NextVec3("the rainbow direction");
        } else if (r.PeekValue(ValueKind::ColorMap)) {
            rb.colorMap = Held<std::vector<scene::ColorMapEntry>>(r.Next().value);
        } else if (r.AcceptKeyword("distance")) {
            rb.distance = r.NextFloat("the rainbow distance");
        } else if (r.AcceptKeyword("jitter")) {
            rb.jitter = r.NextFloat("the rainbow jitter");
        } else if (r.AcceptKeyword("width")) {
            rb.width = r.NextFloat("the rainbow width");
        } else if (r.AcceptKeyword("up")) {
            rb.up = r.NextVec3("the rainbow's up vector");
        } else if (r.AcceptKeyword("falloff_angle")) {
            falloffGiven = true;
            rb.falloffAngle = halfAngle("falloff angle");
        } else if (r.AcceptKeyword("arc_angle")) {
            arcGiven = true;
            rb.arcAngle = halfAngle("arc angle");
        } else {
            r.Unexpected();
        }
    }
    if (arcGiven && !falloffGiven) rb.falloffAngle = rb.arcAngle;
    if (rb.arcAngle < rb.falloffAngle)
        Fail(loc,
             "rainbow: the arc angle is smaller than the falloff angle (POV-Ray: \"Arc angle is "
             "smaller than falloff angle in rainbow.\")");
    rb.falloffWidth = rb.arcAngle - rb.falloffAngle;
    if (std::fabs(glm::dot(rb.antisolar, rb.antisolar)) < kEpsilon)
        Fail(loc,
             "rainbow: the direction vector is zero (POV-Ray: \"Rainbow's direction "
             "vector is zero.\")");
    if (std::fabs(glm::dot(rb.up, rb.up)) < kEpsilon)
        Fail(loc, "rainbow: the up vector is zero (POV-Ray: \"Rainbow's up vector is zero.\")");
    rb.antisolar = glm::normalize(rb.antisolar);
    rb.up = glm::normalize(rb.up);
    if (std::fabs(1.0 - std::fabs(glm::dot(rb.up, rb.antisolar))) < kEpsilon)
        Fail(loc,
             "rainbow: the up and direction vectors are parallel (POV-Ray: \"Rainbow's up "
             "and direction vector are co-linear.\")");
    // Up made perpendicular to the direction, right completing the frame.
    rb.right = glm::normalize(glm::cross(rb.up, rb.antisolar));
    rb.up = glm::normalize(glm::cross(rb.antisolar, rb.right));
    // The colour map starts at the inner edge of the band.
    rb.angle = (rb.angle - 0.5 * rb.width) * (kPi / 180.0);
    rb.width *= kPi / 180.0;
    Value v;
    v.kind = ValueKind::Rainbow;
    v.ref = std::make_shared<const scene::Rainbow>(std::move(rb));
    return v;
}

void Evaluator::AddAtmosphere(const Elem& el) {
    const Value& v = el.value;
    if (v.kind == ValueKind::SkySphere) {
        if (scene_.skySphere)
            Warn(el.loc,
                 "only one sky_sphere is allowed: the last one is used (as POV-Ray "
                 "warns)");
        scene_.skySphere = Held<scene::SkySphere>(v);
    } else if (v.kind == ValueKind::Fog) {
        scene_.fogs.push_back(Held<scene::Fog>(v));
    } else if (v.kind == ValueKind::Rainbow) {
        scene_.rainbows.push_back(Held<scene::Rainbow>(v));
    }
}

void Evaluator::FinishAtmosphere() {
    // POV-Ray picks the sky's composition by the language version in force when the scene
    // ends (its scene data keeps the last #version; without any, it assumes 3.62).
    if (scene_.skySphere)
        scene_.skySphere->legacyLayers = !versionGiven_ || languageVersion_ < 3.7 - 1e-9;
}

}  // namespace nsc::lang
