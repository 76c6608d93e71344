// mesh2 read into scene::Mesh: its corner textures, kept only where a face mixes them.
#include <catch2/catch.hpp>

#include <variant>

#include "lang/lang.h"

using namespace nsc;

namespace {

scene::Mesh ReadMesh(const std::string& text) {
    std::string errs;
    lang::Result r = lang::EvaluateString(text, "test.nsc", {}, [&](const lang::Diagnostic& d) {
        if (d.severity == lang::Diagnostic::Severity::Error) errs += d.text;
    });
    REQUIRE(errs.empty());
    REQUIRE(r.scene);
    REQUIRE(r.scene->objects.size() == 1);
    const auto* mesh = std::get_if<scene::Mesh>(&r.scene->objects[0].shape);
    REQUIRE(mesh);
    return *mesh;
}

}  // namespace

TEST_CASE("mesh2: three texture indices give the corners' textures", "[lang][mesh]") {
    const scene::Mesh m = ReadMesh(
        "mesh2 { vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <0, 1, 0>, <1, 1, 0> }\n"
        "  texture_list { 2, texture { pigment { rgb 1 } }, texture { pigment { rgb x } } }\n"
        "  face_indices { 2, <0, 1, 2>, 0, 1, 1, <1, 3, 2>, 1 } }\n");
    REQUIRE(m.faceTextures == std::vector<std::int32_t>{0, 1});
    REQUIRE(m.cornerTextures == std::vector<std::int32_t>{0, 1, 1, 1, 1, 1});
    const scene::Mesh same = ReadMesh(
        "mesh2 { vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }\n"
        "  texture_list { 1, texture { pigment { rgb 1 } } }\n"
        "  face_indices { 1, <0, 1, 2>, 0, 0, 0 } }\n");
    CHECK(same.cornerTextures.empty());  // nothing to mix
}
