// light_source read into the scene description: kinds, area lights, looks_like,
// projected_through.
#include <catch2/catch.hpp>

#include <cmath>

#include "lang/lang.h"

using namespace nsc;

namespace {

scene::Description Read(const std::string& text, std::string* errors = nullptr) {
    std::string errs;
    lang::Result r = lang::EvaluateString(text, "test.nsc", {}, [&](const lang::Diagnostic& d) {
        if (d.severity == lang::Diagnostic::Severity::Error) errs += d.text;
    });
    if (errors) *errors = errs;
    REQUIRE((errors || errs.empty()));
    return r.scene ? *r.scene : scene::Description{};
}

}  // namespace

TEST_CASE("light_source: spotlight and cylinder set their defaults", "[lang][lights]") {
    scene::Description d = Read(
        "light_source { 0 rgb 1 spotlight }\n"
        "light_source { 0 rgb 1 cylinder point_at -y }\n"
        "light_source { 0 rgb 1 spotlight radius 5 falloff 9 tightness 3 spotlight }\n");
    REQUIRE(d.lights.size() == 3);
    REQUIRE(d.lights[0].kind == scene::Light::Kind::Spot);
    REQUIRE(d.lights[0].radius == 30);
    REQUIRE(d.lights[0].falloff == 45);
    REQUIRE(d.lights[1].kind == scene::Light::Kind::Cylinder);
    REQUIRE(d.lights[1].radius == 0.75);
    REQUIRE(d.lights[1].falloff == 1);
    REQUIRE(d.lights[1].parallel);
    // A second `spotlight` resets the cone, as in POV-Ray.
    REQUIRE(d.lights[2].radius == 30);
    REQUIRE(d.lights[2].tightness == 0);
}

TEST_CASE("light_source: the cone keywords need a cone", "[lang][lights]") {
    std::string errors;
    Read("light_source { 0 rgb 1 radius 5 }\n", &errors);
    REQUIRE(errors.find("needs a spotlight or cylinder light") != std::string::npos);
    Read("light_source { 0 rgb 1 point_at y }\n", &errors);
    REQUIRE(errors.find("'point_at' needs") != std::string::npos);
    // parallel allows point_at.
    scene::Description d = Read("light_source { <0, 5, 0> rgb 1 parallel point_at 0 }\n");
    REQUIRE(d.lights[0].parallel);
    REQUIRE(d.lights[0].pointAt == glm::dvec3(0));
}

TEST_CASE("light_source: area_light and its options, transformed", "[lang][lights]") {
    scene::Description d = Read(
        "light_source { <1, 2, 3> rgb 1 jitter area_light <2, 0, 0>, <0, 0, 4>, 3.7, 5\n"
        "  adaptive 1 circular orient area_illumination off rotate 90*y translate x }\n");
    REQUIRE(d.lights.size() == 1);
    const scene::Light& L = d.lights[0];
    REQUIRE(L.area);
    REQUIRE(L.area->size1 == 3);  // truncated, as POV-Ray does
    REQUIRE(L.area->size2 == 5);
    REQUIRE(L.area->adaptive == 1);
    REQUIRE(L.area->jitter);
    REQUIRE(L.area->circular);
    REQUIRE(L.area->orient);
    REQUIRE_FALSE(L.area->fullIllumination);
    // The axes turn with the light and do not move.
    REQUIRE(L.area->axis1.x == Approx(0).margin(1e-12));
    REQUIRE(L.area->axis1.z == Approx(-2));
    REQUIRE(L.area->axis2.x == Approx(4));
    REQUIRE(L.position.x == Approx(4));
    // Without area_light the options leave a point light.
    d = Read("light_source { 0 rgb 1 jitter adaptive 2 }\n");
    REQUIRE_FALSE(d.lights[0].area);
}

TEST_CASE("light_source: bad area lights", "[lang][lights]") {
    std::string errors;
    Read("light_source { 0 rgb 1 area_light x, z, 0, 3 }\n", &errors);
    REQUIRE(errors.find("at least 1") != std::string::npos);
    Read("light_source { 0 rgb 1 area_light x, z, 1, 3 circular }\n", &errors);
    REQUIRE(errors.find("more than 1 point on each axis") != std::string::npos);
    Read("light_source { 0 rgb 1 area_light x, z, 5000, 5000 }\n", &errors);
    REQUIRE(errors.find("at most") != std::string::npos);
}

TEST_CASE("light_source: looks_like is drawn at the light, casting no shadow", "[lang][lights]") {
    scene::Description d =
        Read("light_source { <0, 2, 0> rgb 1 looks_like { sphere { 0, 0.5 } } translate x }\n");
    REQUIRE(d.lights.size() == 1);
    REQUIRE(d.objects.size() == 1);
    const scene::Object& o = d.objects[0];
    REQUIRE(o.noShadow);
    // Moved to the light's position, then with the light.
    REQUIRE(o.worldFromObject[3].x == Approx(1));
    REQUIRE(o.worldFromObject[3].y == Approx(2));
    // The block's own modifiers come after the move to the light, as in POV-Ray.
    d = Read("light_source { <0, 2, 0> rgb 1 looks_like { sphere { 0, 0.5 } scale 2 } }\n");
    REQUIRE(d.objects[0].worldFromObject[3].y == Approx(4));
    REQUIRE(d.objects[0].worldFromObject[1].y == Approx(2));
    std::string errors;
    Read("light_source { 0 rgb 1 looks_like { sphere { 0, 1 } } looks_like { sphere { 0, 1 } } }",
         &errors);
    REQUIRE(errors.find("only one looks_like") != std::string::npos);
}

TEST_CASE("light_source: projected_through keeps its object with the light", "[lang][lights]") {
    scene::Description d = Read(
        "#declare B = box { -1, 1 }\n"
        "light_source { 0 rgb 1 projected_through { B translate z } translate y }\n");
    REQUIRE(d.lights.size() == 1);
    REQUIRE(d.objects.empty());
    REQUIRE(d.lights[0].projectedThrough);
    REQUIRE(d.lights[0].projectedThrough->worldFromObject[3].y == Approx(1));
    REQUIRE(d.lights[0].projectedThrough->worldFromObject[3].z == Approx(1));
}

TEST_CASE("light_source: media_interaction and media_attenuation are kept", "[lang][lights]") {
    scene::Description d =
        Read("light_source { 0 rgb 1 media_attenuation media_interaction off }\n");
    REQUIRE(d.lights[0].mediaAttenuation);
    REQUIRE_FALSE(d.lights[0].mediaInteraction);
}
