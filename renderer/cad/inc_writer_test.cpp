#include "renderer/cad/inc_writer.h"

#include <catch2/catch.hpp>

#include <string>

#include "tests/cad/inc_reader.h"

using namespace nsc::cad;

namespace {

// A bilinear patch on [0,1]^2 with one triangular loop.
Patch Square() {
    Patch p;
    p.countU = p.countV = 2;
    p.knotsU = p.knotsV = {0, 0, 1, 1};
    p.points = {{0, 0, 0, 1}, {0.1, 0, 0, 1}, {0, 1, 0, 0.5}, {1, 1, -0.0, 1}};
    TrimCurve c;
    c.knots = {0, 0, 1, 1};
    c.points = {{0.25, 0.25, 1}, {0.75, 0.25, 1}};
    TrimCurve d = c;
    d.points = {{0.75, 0.25, 1}, {0.5, 0.75, 2}};
    TrimCurve e = c;
    e.points = {{0.5, 0.75, 2}, {0.25, 0.25, 1}};
    p.loops = {TrimLoop{{c, d, e}}};
    p.kind = "plane";
    return p;
}

int Count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

Model OnePart() {
    Model m;
    m.format = "STEP";
    m.fileUnit = "millimetre";
    Part part;
    part.name = "M_part";
    part.faceCount = 3;
    part.patches = {Square(), Square()};
    part.patches[1].reversed = true;
    part.skipped = {{2, "offset: OpenCASCADE failed"}};
    m.parts.push_back(part);
    m.roots.push_back(Instance{0, -1, kIdentity});
    return m;
}

}  // namespace

TEST_CASE("a single part placed as it is is the top-level object") {
    const std::string inc = WriteInc(OnePart(), IncOptions{"M", "m.stp", 1});
    CHECK(Count(inc, "#declare ") == 1);
    CHECK(inc.find("#declare M = union {") != std::string::npos);
    CHECK(inc.find("3 face(s): 2 written as trimmed nurbs_patch (2 plane), 1 not converted") !=
          std::string::npos);
    // The skipped face keeps its number: the patches are faces 1 and 3.
    CHECK(inc.find("// face 2 not converted: offset: OpenCASCADE failed") != std::string::npos);
    CHECK(inc.find("  // face 1: plane\n") != std::string::npos);
    CHECK(inc.find("  // face 3: plane, reversed (u mirrored)\n") != std::string::npos);
    CHECK(inc.find("the file declares millimetre") != std::string::npos);
}

TEST_CASE("patches read back exactly: 17 digits, -0 as 0") {
    const std::string inc = WriteInc(OnePart(), IncOptions{"M", "m.stp", 1});
    CHECK(inc.find("<0.10000000000000001, 0, 0, 1>") != std::string::npos);
    CHECK(inc.find("-0") == std::string::npos);
    const std::vector<Patch> back = test::ReadIncPatches(inc);
    REQUIRE(back.size() == 2);
    const Patch want = Square();
    CHECK(back[0].points == want.points);
    CHECK(back[0].knotsU == want.knotsU);
    REQUIRE(back[0].loops.size() == 1);
    REQUIRE(back[0].loops[0].curves.size() == 3);
    CHECK(back[0].loops[0].curves[1].points == want.loops[0].curves[1].points);
    CHECK(back[0].loops[0].curves[1].order == 2);
    CHECK_FALSE(back[0].reversed);
    CHECK(back[1].reversed);
    CHECK(back[1].kind == "plane");
}

TEST_CASE("--scale multiplies positions and translations, not weights") {
    Model m = OnePart();
    m.roots[0].placement = {1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1, 30};
    const std::string inc = WriteInc(m, IncOptions{"M", "m.stp", 2});
    const std::vector<Patch> back = test::ReadIncPatches(inc);
    REQUIRE(back.size() == 2);
    CHECK(back[0].points[2] == std::array<double, 4>{0, 2, 0, 0.5});
    CHECK(inc.find("object { M_part matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 20, 40, 60> }") !=
          std::string::npos);
    CHECK(inc.find("millimetre times 2 (--scale)") != std::string::npos);
}

TEST_CASE("assemblies are unions of placed parts, POV-Ray's matrix the map's transpose") {
    Model m = OnePart();
    m.parts[0].color = Rgb{1, 0.5, 0};
    Assembly a;
    a.name = "M_frame";
    a.label = "frame";
    // A quarter turn about z (x -> y, y -> -x) and a move along x.
    a.children = {Instance{0, -1, kIdentity},
                  Instance{0, -1, {0, -1, 0, 5, 1, 0, 0, 0, 0, 0, 1, 0}}};
    m.assemblies.push_back(a);
    m.roots = {Instance{-1, 0, kIdentity}};
    const std::string inc = WriteInc(m, IncOptions{"M", "m.stp", 1});
    CHECK(Count(inc, "#declare ") == 3);
    CHECK(inc.find("#declare M_part = union {") < inc.find("#declare M_frame = union {"));
    CHECK(inc.find("#declare M_frame = union {") < inc.find("#declare M = union {"));
    CHECK(inc.find("  object { M_part }\n") != std::string::npos);
    CHECK(inc.find("  object { M_part matrix <0, 1, 0, -1, 0, 0, 0, 0, 1, 5, 0, 0> }\n") !=
          std::string::npos);
    CHECK(inc.find("  object { M_frame }\n") != std::string::npos);
    CHECK(inc.find("  texture { pigment { rgb <1, 0.5, 0> } }\n}") != std::string::npos);
}
