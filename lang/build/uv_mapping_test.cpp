// The object's uv_mapping: the flag, the textures its later transforms leave, a CSG's parts.
#include <catch2/catch.hpp>

#include <variant>

#include "lang/lang.h"

using namespace nsc;

namespace {

scene::Description Read(const std::string& text) {
    std::string errs;
    lang::Result r = lang::EvaluateString(text, "test.nsc", {}, [&](const lang::Diagnostic& d) {
        if (d.severity == lang::Diagnostic::Severity::Error) errs += d.text;
    });
    REQUIRE(errs.empty());
    REQUIRE(r.scene);
    return *r.scene;
}

}  // namespace

TEST_CASE("uv_mapping: the object's textures stay in (u, v)", "[lang][uv_mapping]") {
    const scene::Description d = Read(
        "sphere { 0, 1 uv_mapping pigment { checker rgb 1 rgb 0 scale 0.25 } scale 2 "
        "translate x }\n"
        "sphere { 0, 1 pigment { checker rgb 1 rgb 0 scale 0.25 } scale 2 }\n");
    REQUIRE(d.objects.size() == 2);
    CHECK(d.objects[0].uvMapping);
    CHECK_FALSE(d.objects[1].uvMapping);
    // The pigment's own scale alone: 4 from the point to the pattern.
    const glm::dmat4& uv = d.objects[0].texture.pigment.patternFromWorld;
    CHECK(uv[0][0] == Approx(4));
    CHECK(uv[3][0] == Approx(0).margin(1e-12));
    // Without uv_mapping the object's scale moves it too.
    CHECK(d.objects[1].texture.pigment.patternFromWorld[0][0] == Approx(2));
}

TEST_CASE("uv_mapping: a CSG's reaches its parts", "[lang][uv_mapping]") {
    const scene::Description d = Read(
        "union { sphere { 0, 1 pigment { rgb y } } box { -1, 1 } uv_mapping pigment { rgb x } "
        "scale 3 }\n");
    REQUIRE(d.objects.size() == 1);
    const auto* csg = std::get_if<scene::Csg>(&d.objects[0].shape);
    REQUIRE(csg);
    REQUIRE(csg->children.size() == 2);
    for (const scene::Object& part : csg->children) {
        CHECK(part.uvMapping);
        CHECK(part.texture.pigment.patternFromWorld[0][0] == Approx(1));
    }
}
