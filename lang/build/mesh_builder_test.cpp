// mesh and mesh2 read into scene::Mesh: a triangle's own transform turns its normals with its
// corners; mesh2's corner textures, kept only where a face mixes them.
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

TEST_CASE("mesh: a smooth triangle's transform turns its normals", "[lang][mesh]") {
    // Normals along -z and +x, turned by 90 degrees about y (x -> -z, z -> x) and scaled
    // unevenly, which a normal undergoes by the inverse transpose.
    const scene::Mesh m = ReadMesh(
        "mesh { smooth_triangle { <0, 0, 0>, <0, 0, -2>, <1, 0, 0>, <1, 0, 0>, <0, 1, 0>, "
        "<0, 1, 1> rotate 90 * y scale <1, 1, 2> } }\n");
    REQUIRE(m.normals.size() == 3);
    REQUIRE(m.vertices.size() == 3);
    CHECK(m.vertices[1].x == Approx(0).margin(1e-12));
    CHECK(m.vertices[1].z == Approx(-2));
    // -z turns to -x (unit after the scale along z).
    CHECK(m.normals[0].x == Approx(-1));
    CHECK(m.normals[0].z == Approx(0).margin(1e-12));
    // +x turns to -z: scaled by 1/2 along z, made unit again.
    CHECK(m.normals[1].x == Approx(0).margin(1e-12));
    CHECK(m.normals[1].z == Approx(-1));
    // <0, 1, 1> turns to <1, 1, 0>, which the scale leaves: unit.
    CHECK(m.normals[2].x == Approx(std::sqrt(0.5)));
    CHECK(m.normals[2].y == Approx(std::sqrt(0.5)));
    CHECK(m.normals[2].z == Approx(0).margin(1e-12));
}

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
