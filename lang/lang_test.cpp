// Unit tests of the language front end through its public API (EvaluateString).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "lang/lang.h"

using namespace nsc;

namespace {

struct Run {
    lang::Result result;
    std::string debug, errors, warnings;
    const scene::Description& Scene() const { return *result.scene; }
};

Run Eval(const std::string& text, lang::Options options = {},
         const std::string& name = "test.nsc") {
    Run r;
    r.result = lang::EvaluateString(text, name, options, [&](const lang::Diagnostic& d) {
        switch (d.severity) {
            case lang::Diagnostic::Severity::Debug:
                r.debug += d.text;
                break;
            case lang::Diagnostic::Severity::Error:
                r.errors += d.text;
                break;
            default:
                r.warnings += d.text;
                break;
        }
    });
    return r;
}

void CheckVec(glm::dvec3 a, glm::dvec3 b, double eps = 1e-12) {
    INFO("got <" << a.x << ", " << a.y << ", " << a.z << "> want <" << b.x << ", " << b.y << ", "
                 << b.z << ">");
    CHECK(glm::length(a - b) <= eps);
}

}  // namespace

TEST_CASE("debug output and str() formatting follow POV-Ray", "[lang]") {
    Run r = Eval(
        "#debug concat(str(-3.5,-8,2), \"|\", str(2,0,0), \"|\", str(0.5,3,1), \"|\", "
        "str(1/3,0,-1), \"\\n\")");
    CHECK(r.errors.empty());
    CHECK(r.debug == "-0003.50|2|0.5|0.333333\n");
}

TEST_CASE("rand() reproduces POV-Ray 3.7's generator", "[lang]") {
    // Values printed by POV-Ray 3.7.0.10 for seed(42).
    Run r = Eval(
        "#declare S = seed(42);\n#debug concat(str(rand(S),0,10), \" \", "
        "str(rand(S),0,10), \"\\n\")");
    CHECK(r.debug == "0.7235829112 0.3299792596\n");
}

TEST_CASE("#debug lines wrap at 80 columns like POV-Ray's console", "[lang]") {
    std::string a79(79, 'a');
    Run r = Eval("#debug \"" + a79 + " bcd\\n\"");
    CHECK(r.debug == a79 + "\n bcd\n");
    std::string a100(100, 'a');
    r = Eval("#debug \"" + a100 + "\\n\"");
    CHECK(r.debug == std::string(80, 'a') + "\n" + std::string(20, 'a') + "\n");
}

TEST_CASE("#debug prints whole lines only, as POV-Ray's debug stream", "[lang]") {
    Run r = Eval("#debug \"partial\"\n#warning \"w\"\n#debug \"next\\n\"\n#debug \"lost\"\n");
    CHECK(r.debug == "partialnext\n");
    CHECK(r.warnings == "File 'test.nsc' line 2: Parse Warning: w\n");
}

TEST_CASE("errors are located, quoted with a caret, and several are reported", "[lang]") {
    Run r = Eval("#declare A = ;\n#declare B = 1;\n#declare C = * 2;\n");
    CHECK(r.result.errors == 2);
    CHECK(!r.result.scene);
    CHECK(r.errors.find("test.nsc:1:14: error: expected a value") != std::string::npos);
    CHECK(r.errors.find("test.nsc:3:14: error:") != std::string::npos);
    CHECK(r.errors.find("  #declare A = ;\n               ^\n") != std::string::npos);
}

TEST_CASE("macro-call chain appears as notes", "[lang]") {
    Run r = Eval("#macro Inner() #declare Q = Nope; #end\n#macro Outer() Inner() #end\nOuter()\n");
    CHECK(r.result.errors == 1);
    CHECK(r.errors.find("test.nsc:1:29: error: undefined identifier 'Nope'") != std::string::npos);
    auto inner = r.errors.find("test.nsc:2:16: note: in macro 'Inner' called here");
    auto outer = r.errors.find("test.nsc:3:1: note: in macro 'Outer' called here");
    CHECK(inner != std::string::npos);
    CHECK(outer != std::string::npos);
    CHECK(inner < outer);
}

TEST_CASE("include search order, include chain notes and cycles", "[lang]") {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("nsc_lang_test_" + std::to_string(::getpid()));
    fs::create_directories(dir / "inc");
    std::ofstream(dir / "inc" / "lib.inc") << "#declare FromLib = 5;\n";
    std::ofstream(dir / "inc" / "bad.inc") << "\n#declare X = Missing;\n";
    std::ofstream(dir / "inc" / "self.inc") << "#include \"self.inc\"\n";
    lang::Options o;
    o.includePaths.push_back((dir / "inc").string());
    o.useEnvironmentIncludePath = false;
    Run r = Eval("#include \"lib.inc\"\n#debug concat(str(FromLib,0,0), \"\\n\")\n", o);
    CHECK(r.errors.empty());
    CHECK(r.debug == "5\n");
    r = Eval("#include \"bad.inc\"\n", o);
    CHECK(r.errors.find("bad.inc:2:14: error: undefined identifier 'Missing'") !=
          std::string::npos);
    CHECK(r.errors.find("test.nsc:1:1: note: in file included from here") != std::string::npos);
    r = Eval("#include \"self.inc\"\n", o);
    CHECK(r.errors.find("include cycle: test.nsc -> self.inc -> self.inc -> ... reached the "
                        "include depth limit of 64 files") != std::string::npos);
    // The 64 levels of notes are cut to both ends of the chain.
    CHECK(r.errors.find("note: ... and 51 more included files ...") != std::string::npos);
    // Re-entering a file is legal (as in POV-Ray) when a guard stops the recursion.
    std::ofstream(dir / "inc" / "guard.inc")
        << "#ifndef (G)\n#declare G = 1;\n#declare Runs = Runs + 1;\n"
           "#include \"guard.inc\"\n#end\n";
    r = Eval(
        "#declare Runs = 0;\n#include \"guard.inc\"\n#include \"guard.inc\"\n"
        "#debug concat(str(Runs,0,0), \"\\n\")\n",
        o);
    CHECK(r.errors.empty());
    CHECK(r.debug == "1\n");
    r = Eval("#include \"nowhere.inc\"\n", o);
    CHECK(r.errors.find("cannot find include file 'nowhere.inc'") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("defines from options are floats, vectors or strings", "[lang]") {
    lang::Options o;
    o.defines = {{"N", "2*3"}, {"V", "<1,2,3>"}, {"S", "\"hi\""}};
    Run r = Eval("#debug concat(str(N,0,0), str(V.y,0,0), S, \"\\n\")", o);
    CHECK(r.debug == "62hi\n");
}

TEST_CASE("limits stop runaway scenes with a named limit", "[lang]") {
    lang::Options o;
    o.limits.maxLoopIterations = 1000;
    Run r = Eval("#while (1) #end", o);
    CHECK(r.errors.find("Limits::maxLoopIterations") != std::string::npos);
    r = Eval("#macro R() R() #end\nR()\n");
    CHECK(r.errors.find("Limits::maxMacroDepth") != std::string::npos);
    o.limits.maxArraySize = 100;
    r = Eval("#declare A = array[11][10];", o);
    CHECK(r.errors.find("Limits::maxArraySize") != std::string::npos);
    o.limits.maxStringLength = 10;
    r = Eval("#declare S = concat(\"123456\", \"789012\");", o);
    CHECK(r.errors.find("Limits::maxStringLength") != std::string::npos);
    o.limits.maxObjects = 3;
    r = Eval("#for (I, 1, 4) sphere { 0, 1 } #end", o);
    CHECK(r.errors.find("Limits::maxObjects") != std::string::npos);
}

TEST_CASE("default camera is POV-Ray's", "[lang][camera]") {
    Run r = Eval("sphere { 0, 1 }");
    const scene::Camera& c = r.Scene().camera;
    CheckVec(c.location, {0, 0, 0});
    CheckVec(c.direction, {0, 0, 1});
    CheckVec(c.right, {1.33, 0, 0});
    CheckVec(c.up, {0, 1, 0});
}

TEST_CASE("camera angle and look_at resolve as POV-Ray 3.7 does", "[lang][camera]") {
    Run r = Eval("camera { location <0, 0, -5> right x*4/3 angle 90 look_at <0, 0, 0> }");
    REQUIRE(r.errors.empty());
    const scene::Camera& c = r.Scene().camera;
    // angle 90: |direction| = |right| / tan(45 deg) / 2 = 2/3; look_at keeps the lengths.
    CheckVec(c.direction, {0, 0, 2.0 / 3.0});
    CheckVec(c.right, {4.0 / 3.0, 0, 0});
    CheckVec(c.up, {0, 1, 0});
    // Looking down -x from +x: right = sky x direction (left-handed), up = direction x right.
    r = Eval("camera { location <5, 0, 0> look_at <0, 0, 0> }");
    const scene::Camera& d = r.Scene().camera;
    CheckVec(d.direction, {-1, 0, 0});
    CheckVec(d.right, {0, 0, 1.33});
    CheckVec(d.up, {0, 1, 0});
    // A right-handed right vector (negative x) stays right-handed after look_at.
    r = Eval("camera { right -x look_at <0, 0, 1> }");
    CheckVec(r.Scene().camera.right, {-1, 0, 0});
    // sky z turns the frame.
    r = Eval("camera { location <0, -5, 0> sky z look_at <0, 0, 0> }");
    CheckVec(r.Scene().camera.up, {0, 0, 1});
    CheckVec(r.Scene().camera.direction, {0, 1, 0});
}

TEST_CASE("camera transforms apply after look_at", "[lang][camera]") {
    Run r = Eval("camera { location <0, 0, -5> look_at 0 translate <1, 2, 3> rotate <0, 90, 0> }");
    const scene::Camera& c = r.Scene().camera;
    // translate to <1,2,-2>, then rotate 90 about y (x' = z, z' = -x): <-2, 2, -1>.
    CheckVec(c.location, {-2, 2, -1});
    CheckVec(c.direction, {1, 0, 0});
}

TEST_CASE("orthographic camera sizes right and up by the look_at distance", "[lang][camera]") {
    Run r = Eval("camera { orthographic location <0, 0, -10> look_at 0 }");
    const scene::Camera& c = r.Scene().camera;
    CHECK(c.kind == scene::Camera::Kind::Orthographic);
    CheckVec(c.right, {13.3, 0, 0});
    CheckVec(c.up, {0, 10, 0});
    r = Eval("camera { orthographic location <0, 0, -10> up y*2 right x*2 look_at 0 }");
    CheckVec(r.Scene().camera.right, {2, 0, 0});
}

TEST_CASE("camera types keep their vectors and read their angles", "[lang][camera]") {
    using K = scene::Camera::Kind;
    const std::pair<const char*, K> types[] = {
        {"fisheye", K::Fisheye},      {"ultra_wide_angle", K::UltraWideAngle},
        {"omnimax", K::Omnimax},      {"panoramic", K::Panoramic},
        {"cylinder 1", K::Cylinder1}, {"cylinder 2", K::Cylinder2},
        {"cylinder 3", K::Cylinder3}, {"cylinder 4.9", K::Cylinder4},
        {"spherical", K::Spherical}};
    for (const auto& [type, kind] : types) {
        INFO(type);
        Run r =
            Eval(std::string("camera { ") + type + " location <0, 0, -5> angle 200 look_at 0 }");
        const scene::Camera& c = r.Scene().camera;
        CHECK(c.kind == kind);
        CHECK(r.warnings.find("not supported") == std::string::npos);
        // The angle does not touch the direction of these types.
        CheckVec(c.direction, {0, 0, 1});
        if (kind != K::Spherical) CHECK(c.angle == 200);
    }
    Run r = Eval("camera { spherical angle 180 }");
    CHECK(r.Scene().camera.hAngle == 180);
    CHECK(r.Scene().camera.vAngle == 90);
    r = Eval("camera { spherical angle 120, 60 }");
    CHECK(r.Scene().camera.hAngle == 120);
    CHECK(r.Scene().camera.vAngle == 60);
    r = Eval("camera { spherical }");
    CHECK(r.Scene().camera.hAngle == 360);
    CHECK(r.Scene().camera.vAngle == 180);
    // A copy keeps the type; a perspective camera still needs an angle below 180.
    r = Eval("#declare C = camera { fisheye angle 270 }\ncamera { C location <1, 0, 0> }");
    CHECK(r.Scene().camera.kind == K::Fisheye);
    CHECK(r.Scene().camera.angle == 270);
}

TEST_CASE("camera focal blur and normal", "[lang][camera]") {
    // The focal point's distance from the untransformed location.
    Run r = Eval(
        "camera { location <0, 0, -5> look_at 0 aperture 0.5 blur_samples 20 "
        "focal_point <0, 3, -1> translate x }");
    const scene::Camera& c = r.Scene().camera;
    CHECK(c.aperture == 0.5);
    CHECK(c.blurSamples == 20);
    CHECK(c.blurSamplesMin == 0);
    CHECK(c.focalDistance == Approx(5.0));
    CHECK(c.confidence == Approx(0.9));
    CHECK(c.variance == Approx(1e-4));
    // Without focal_point: the direction's length as angle or look_at left it (else 1).
    r = Eval("camera { direction <0, 0, 3> aperture 1 blur_samples 4, 9 }");
    CHECK(r.Scene().camera.focalDistance == 1.0);
    CHECK(r.Scene().camera.blurSamplesMin == 4);
    CHECK(r.Scene().camera.blurSamples == 9);
    r = Eval("camera { direction <0, 0, 3> look_at <0, 0, 1> aperture 1 blur_samples 4 }");
    CHECK(r.Scene().camera.focalDistance == Approx(3.0));
    r = Eval("camera { right x angle 90 confidence 0.5 variance 0.01 }");
    CHECK(r.Scene().camera.focalDistance == Approx(0.5));
    CHECK(r.Scene().camera.confidence == 0.5);
    CHECK(r.Scene().camera.variance == 0.01);
    // An illegal confidence keeps the default, with a warning.
    r = Eval("camera { confidence 1.5 }");
    CHECK(r.Scene().camera.confidence == Approx(0.9));
    CHECK(r.warnings.find("illegal confidence") != std::string::npos);
    r = Eval("camera { normal { bumps 0.5 scale 0.1 } }");
    REQUIRE(r.Scene().camera.normal);
    CHECK(r.Scene().camera.normal->kind == scene::Normal::Kind::Bumps);
    CHECK(r.warnings.find("not supported") == std::string::npos);
}

TEST_CASE("dump shows the camera's kind, angles, normal and focal blur", "[lang][camera]") {
    Run r = Eval("camera { cylinder 3 angle 120 normal { bumps 0.2 } }");
    std::string text = lang::DumpScene(r.Scene(), false);
    CHECK(text.find("camera kind cylinder 3 ") != std::string::npos);
    CHECK(text.find(" angle 120") != std::string::npos);
    CHECK(text.find(" normal yes") != std::string::npos);
    r = Eval("camera { spherical angle 90 aperture 0.5 blur_samples 3, 12 focal_point <0, 0, 4> }");
    text = lang::DumpScene(r.Scene(), false);
    CHECK(text.find(" h_angle 90 v_angle 45") != std::string::npos);
    CHECK(text.find(" blur_samples 3 12 focal_distance 4") != std::string::npos);
    CHECK(lang::DumpScene(r.Scene(), true).find("\"blur_samples\": [3, 12]") != std::string::npos);
}

TEST_CASE("transforms compose in order and move textures given before them", "[lang]") {
    Run r = Eval(
        "sphere { 0, 1 pigment { checker } scale 2 translate x }\n"
        "sphere { 0, 1 scale 2 pigment { checker } translate x }\n");
    REQUIRE(r.errors.empty());
    const auto& objs = r.Scene().objects;
    REQUIRE(objs.size() == 2);
    glm::dmat4 want = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, 0)) *
                      glm::scale(glm::dmat4(1.0), glm::dvec3(2));
    for (const auto& o : objs)
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) CHECK(o.worldFromObject[c][k] == Approx(want[c][k]));
    glm::dvec4 p(3, 0, 0, 1);                                     // world point
    glm::dvec4 a = objs[0].texture.pigment.patternFromWorld * p;  // both transforms undone
    glm::dvec4 b = objs[1].texture.pigment.patternFromWorld * p;  // only the translate
    CHECK(a.x == Approx(1.0));
    CHECK(b.x == Approx(2.0));
}

TEST_CASE("macros supply parts of a block: modifier lists, textures, colours, components",
          "[lang][macros]") {
    // What POV-Ray users put in macros: a list of modifiers (transforms, flags, a texture)
    // called inside an object block, a colour inside a pigment, several of a vector's
    // components, a list of objects inside a union, and camera settings.
    Run r = Eval(
        "#macro Mods(S) scale S translate <1, 2, 3> no_shadow #end\n"
        "#macro Tex() texture { pigment { rgb <1, 0, 0> } finish { phong 0.5 } } #end\n"
        "#macro Col() rgb <0.2, 0.4, 0.6> #end\n"
        "#macro XY() 4, 5 #end\n"
        "#macro Pair() sphere { 0, 1 } box { -1, 1 } #end\n"
        "#macro Cam() location <0, 1, -5> look_at <0, 1, 0> #end\n"
        "sphere { 0, 1 Mods(2) Tex() }\n"
        "sphere { <XY(), 6>, 1 pigment { color Col() } }\n"
        "union { Pair() Mods(1) }\n"
        "camera { Cam() }\n");
    REQUIRE(r.errors.empty());
    const auto& objs = r.Scene().objects;
    REQUIRE(objs.size() == 3);
    glm::dmat4 want = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                      glm::scale(glm::dmat4(1.0), glm::dvec3(2));
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) CHECK(objs[0].worldFromObject[c][k] == Approx(want[c][k]));
    CHECK(objs[0].noShadow);
    CHECK(objs[0].texture.pigment.color1.r == 1.0);
    CHECK(objs[0].texture.finish.phong == 0.5);
    CheckVec(std::get<scene::Sphere>(objs[1].shape).center, {4, 5, 6});
    CHECK(objs[1].texture.pigment.color1.b == Approx(0.6));
    const auto& u = std::get<scene::Csg>(objs[2].shape);
    CHECK(u.children.size() == 2);
    CHECK(objs[2].noShadow);
    CheckVec(r.Scene().camera.location, {0, 1, -5});
}

TEST_CASE("a macro or include file that leaves a block open is rejected with a clear error",
          "[lang][macros]") {
    // POV-Ray pastes tokens, so a macro may open a block that its caller closes; nsc parses
    // each macro body and include file on its own and says so.
    Run r = Eval("#macro Open() sphere { 0, 1 #end\nOpen() pigment { rgb 1 } }\n");
    CHECK(r.result.errors >= 1);
    CHECK(r.errors.find("macro 'Open' (test.nsc:1:1) opens a block it does not close") !=
          std::string::npos);
    r = Eval("#macro Close() } #end\nsphere { 0, 1 Close()\n");
    CHECK(r.errors.find("macro 'Close' (test.nsc:1:1) closes a block it did not open") !=
          std::string::npos);
}

TEST_CASE("rotate follows POV-Ray's x, then y, then z order", "[lang]") {
    Run r = Eval(
        "#declare V = vrotate(<1, 0, 0>, <0, 90, 90>);\n"
        "#debug concat(str(V.x,0,3), \" \", str(V.y,0,3), \" \", str(V.z,0,3), \"\\n\")");
    // about y: <1,0,0> -> <0,0,-1>; then about z leaves it.
    CHECK(r.debug == "0.000 0.000 -1.000\n");
}

TEST_CASE("CSG children carry world transforms and inherit the parent's texture", "[lang]") {
    Run r = Eval(
        "union { sphere { 0, 1 } sphere { x, 1 pigment { rgb <0, 1, 0> } }\n"
        "  pigment { rgb <1, 0, 0> } translate y }");
    REQUIRE(r.errors.empty());
    const auto& u = std::get<scene::Csg>(r.Scene().objects.at(0).shape);
    REQUIRE(u.children.size() == 2);
    CHECK(u.children[0].texture.pigment.color1.r == 1.0);
    CHECK(u.children[1].texture.pigment.color1.g == 1.0);
    CHECK(u.children[0].worldFromObject[3][1] == 1.0);
    CHECK(u.children[1].worldFromObject[3][1] == 1.0);
}

TEST_CASE("bicubic_patch becomes an exact Bezier NURBS with POV-Ray's point order", "[lang]") {
    std::string pts;
    for (int k = 0; k < 16; ++k) {
        pts += '<';
        pts += std::to_string(k);
        pts += ", ";
        pts += std::to_string(k % 4);
        pts += ", 0> ";
    }
    Run r = Eval("bicubic_patch { type 1 u_steps 3 " + pts + "}");
    REQUIRE(r.errors.empty());
    const auto& p = std::get<scene::NurbsPatch>(r.Scene().objects.at(0).shape);
    CHECK(p.orderU == 4);
    CHECK(p.knotsU == std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1});
    // P(i, j) = P_{4i+j+1}: u runs over the rows of four points, v along a row.
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) CHECK(p.points[size_t(i + 4 * j)].x == double(4 * i + j));
}

TEST_CASE("nurbs_patch defaults and array input", "[lang][nurbs]") {
    Run r = Eval(
        "#declare P = array[2][3] { {<0,0,0>, <1,0,0>, <2,0,0,2>}, {<0,1,0>, <1,1,1>, <2,1,0>} };\n"
        "nurbs_patch { order <3, 2> size <3, 2> points P }");
    REQUIRE(r.errors.empty());
    const auto& p = std::get<scene::NurbsPatch>(r.Scene().objects.at(0).shape);
    CHECK(p.knotsU == std::vector<double>{0, 0, 0, 1, 1, 1});
    CHECK(p.knotsV == std::vector<double>{0, 0, 1, 1});
    CHECK(p.points.size() == 6);
    CHECK(p.points[2].w == 2.0);
    CHECK(p.points[4].z == 1.0);
    CHECK(p.uRange == glm::dvec2(0, 1));
    r = Eval(
        "nurbs_patch { order <2,2> size <3,2> u_knots {0, 0, 1, 3, 3} points { 0*x x 2*x y x+y "
        "2*x+y } }");
    CHECK(r.errors.find("must be <x, y, z> or <x, y, z, w>") == std::string::npos);
    REQUIRE(r.errors.empty());
    CHECK(std::get<scene::NurbsPatch>(r.Scene().objects.at(0).shape).uRange == glm::dvec2(0, 3));
}

TEST_CASE("nurbs_patch rejects every kind of bad data at the object", "[lang][nurbs]") {
    const char* pts = " points { <0,0,0> <1,0,0> <0,1,0> <1,1,0> } }";
    struct Case {
        std::string body, message;
    };
    std::vector<Case> cases = {
        {"nurbs_patch { size <2,2>" + std::string(pts), "'order <OU, OV>' is required"},
        {"nurbs_patch { order <2,2>" + std::string(pts), "'size <NU, NV>' is required"},
        {"nurbs_patch { order <2,2> size <2,2> }", "'points { ... }' is required"},
        {"nurbs_patch { order <1,2> size <2,2>" + std::string(pts), "out of range"},
        {"nurbs_patch { order <2.5,2> size <2,2>" + std::string(pts), "whole numbers"},
        {"nurbs_patch { order <2,2> size <1,2>" + std::string(pts), "at least the order"},
        {"nurbs_patch { order <2,2> size <2,2> u_knots {0,1,1}" + std::string(pts),
         "u_knots has 3 values, expected 4"},
        {"nurbs_patch { order <2,2> size <2,2> v_knots {0,1,0.5,1}" + std::string(pts),
         "non-decreasing"},
        {"nurbs_patch { order <2,2> size <2,2> u_knots {0,1,1,2}" + std::string(pts), "zero width"},
        {"nurbs_patch { order <2,2> size <2,2> u_range <1, 0>" + std::string(pts),
         "empty or inverted"},
        {"nurbs_patch { order <2,2> size <2,2> u_range <0.5, 0.5>" + std::string(pts),
         "empty or inverted"},
        {"nurbs_patch { order <2,2> size <2,2> v_range <-1, 0.5>" + std::string(pts),
         "outside the knot domain"},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0> <0,1,0> } }",
         "points has 3 entries, expected 4"},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0> <0,1,0> <1,1,0,-1> } }",
         "weight -1"},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0> <0,1,0> <1,1,1e300*1e300> "
         "} }",
         "not finite"},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0> <0,1,0> <1,1> } }",
         "must be <x, y, z> or <x, y, z, w>"},
        {"nurbs_patch { order <2,2> size <2,2> u_knots {0,0,1,1e300*1e300}" + std::string(pts),
         "not a finite number"},
    };
    for (const Case& c : cases) {
        INFO(c.body);
        Run r = Eval(c.body);
        CHECK(r.result.errors == 1);
        CHECK(r.errors.find("nurbs_patch: ") != std::string::npos);
        CHECK(r.errors.find(c.message) != std::string::npos);
        CHECK(r.errors.find("test.nsc:1:") == 0);
    }
}

TEST_CASE("lights, spotlights and global settings", "[lang]") {
    Run r = Eval(
        "global_settings { assumed_gamma 1.0 max_trace_level 7 ambient_light rgb 0.5 "
        "nurbs_method clip secondary_method mesh }\n"
        "background { rgb <0.1, 0.2, 0.3> }\n"
        "light_source { <1, 2, 3> color rgb <1, 1, 0> spotlight point_at <0, 0, 0> "
        "radius 10 falloff 20 tightness 5 shadowless fade_distance 4 fade_power 2 "
        "translate x }\n");
    REQUIRE(r.errors.empty());
    const auto& s = r.Scene().settings;
    CHECK(s.assumedGammaSet);
    CHECK(s.maxTraceLevel == 7);
    CHECK(s.ambientLight.g == 0.5);
    CHECK(s.nurbsMethod == scene::NurbsMethod::Clip);
    CHECK(s.secondaryMethod == scene::NurbsMethod::Mesh);
    CHECK(s.background.b == Approx(0.3));
    REQUIRE(r.Scene().lights.size() == 1);
    const auto& L = r.Scene().lights[0];
    CHECK(L.kind == scene::Light::Kind::Spot);
    CheckVec(L.position, {2, 2, 3});
    CheckVec(L.pointAt, {1, 0, 0});
    CHECK(L.radius == 10);
    CHECK(L.falloff == 20);
    CHECK(L.tightness == 5);
    CHECK(L.shadowless);
    CHECK(L.fadeDistance == 4);
    CHECK(L.fadePower == 2);
    r = Eval("global_settings { nurbs_method fast }");
    CHECK(r.errors.find("unknown nurbs_method 'fast'") != std::string::npos);
}

TEST_CASE("finish and declared textures", "[lang]") {
    Run r = Eval(
        "#declare F = finish { ambient 0.2 diffuse 0.7 phong 0.5 phong_size 20 specular 0.3 "
        "roughness 0.01 brilliance 2 reflection { 0.1, 0.4 } metallic }\n"
        "#declare T = texture { pigment { rgb <1, 0, 0> } finish { F } }\n"
        "sphere { 0, 1 texture { T } interior { ior 1.5 } no_shadow }\n");
    REQUIRE(r.errors.empty());
    const auto& o = r.Scene().objects.at(0);
    CHECK(o.texture.finish.ambient.r == Approx(0.2));
    CHECK(o.texture.finish.diffuse == Approx(0.7));
    CHECK(o.texture.finish.phongSize == 20);
    CHECK(o.texture.finish.reflection.r == Approx(0.4));
    CHECK(o.texture.finish.metallic == 1.0);
    CHECK(o.texture.pigment.color1.r == 1.0);
    CHECK(o.interior.ior == 1.5);
    CHECK(o.noShadow);
}

TEST_CASE("dump is stable and lists objects by index", "[lang]") {
    Run r = Eval("sphere { 0, 1 }\nbox { -1, 1 }\n");
    std::string text = lang::DumpScene(r.Scene(), false);
    CHECK(text == lang::DumpScene(r.Scene(), false));
    CHECK(text.find("object 0 sphere center <0, 0, 0> radius 1") != std::string::npos);
    CHECK(text.find("object 1 box corner1 <-1, -1, -1> corner2 <1, 1, 1>") != std::string::npos);
    std::string json = lang::DumpScene(r.Scene(), true);
    CHECK(json.find("\"index\": \"1\", \"kind\": \"box\"") != std::string::npos);
    CHECK(json.front() == '{');
}

TEST_CASE("unused declarations warn only for the main file", "[lang]") {
    Run r = Eval("#declare Used = 1;\n#declare Unused = 2;\n#debug str(Used,0,0)\n");
    CHECK(r.warnings.find("test.nsc:2:1: warning: 'Unused' is declared but never used") !=
          std::string::npos);
    CHECK(r.warnings.find("'Used'") == std::string::npos);
}

TEST_CASE("malformed input never crashes", "[lang][robust]") {
    std::vector<std::string> inputs = {
        "",
        "{",
        "}",
        "sphere {",
        "#if (1)",
        "#macro M(",
        "<1,2",
        "\"abc",
        "/* ...",
        std::string("\x00\x01\xff\xfe", 4),
        "#declare = 1;",
        "#declare A[1] = 2;",
        "array[3]",
        "#for (I, 0, 1e300, 1e-300) #end",
        "#declare A = 1e308 * 10;",
        "sphere { 0, 1 pigment { checker rgb 1 rgb 0 rgb 2 } }",
        "object { 1 }",
        "camera { location 0 look_at 0 }",
        "mesh { }",
        "union { }",
        std::string(3000, '('),
        std::string(3000, '<'),
        std::string(5000, '-') + "1",
    };
    lang::Options o;
    o.limits.maxLoopIterations = 10000;
    for (const std::string& in : inputs) {
        INFO(in.substr(0, 40));
        Run r = Eval(in, o);
        if (!in.empty()) CHECK((r.result.errors > 0 || r.result.scene.has_value()));
    }
}

TEST_CASE("geometry beyond the magnitude limit is a located error at the field",
          "[lang][numbers]") {
    // Each body has one value beyond 1e30 (or a transform that takes the object there); the
    // message names the field, and its location is that field's (or the transform's) column.
    struct Case {
        std::string body, message;
        int column;
    };
    const std::string pts = " points { <0,0,0> <1,0,0> <0,1,0> <1,1,0> } }";
    std::vector<Case> cases = {
        {"sphere { 0, 1e308 }", "sphere: the radius is 1e+308, too large", 13},
        {"sphere { <0, 1e31, 0>, 1 }", "sphere: a coordinate of the centre is 1e+31", 10},
        {"box { -1e31, 1 }", "box: a coordinate of the first corner is -1e+31", 7},
        {"plane { y, 1e40 }", "plane: the distance is 1e+40", 12},
        {"cylinder { 0, 1e31*y, 1 }", "cylinder: a coordinate of the cap point is 1e+31", 15},
        {"cone { 0, 1, y, -1e31 }", "cone: the cap radius is -1e+31", 17},
        {"torus { 1, 1e31 }", "torus: the minor radius is 1e+31", 12},
        {"triangle { 0, x, 1e31*y }", "triangle: a coordinate of corner 3 is 1e+31", 18},
        {"smooth_triangle { 0, y, x, y, z, <0, 1e31, 0> }",
         "smooth_triangle: a coordinate of normal 3 is 1e+31", 34},
        {"light_source { <0, 0, 1e31>, rgb 1 }", "light_source: a coordinate of the light position",
         16},
        {"nurbs_patch { order <2,2> size <2,2> v_knots { 0, 0, 1e31, 1e31 }" + pts,
         "nurbs_patch: v_knots value 3 is 1e+31", 38},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0> <0,1,0> <1,1,-1e31> } }",
         "nurbs_patch: a coordinate of point 4 is -1e+31", 38},
        {"nurbs_patch { order <2,2> size <2,2> points { <0,0,0> <1,0,0,1e-31> <0,1,0> <1,1,0> } }",
         "point 2 has weight 1e-31; weights must be from 1e-30 to 1e+30", 38},
        {"sphere { 0, 1 translate 1e31*x }",
         "sphere: after this translate, the farthest world coordinate the object reaches is 1e+31",
         15},
        {"sphere { 0, 1 scale 1e31 }", "the object's largest scale factor is 1e+31", 15},
        {"sphere { 0, 1 scale <1, 1e-31, 1> }",
         "the object's smallest scale factor is 1e-31, too small", 15},
        {"#declare T = transform { scale 1e20 }\nsphere { 0, 1e15 transform T }",
         "sphere: after this transform, the farthest world coordinate the object reaches is 1e+35",
         18},
        {"#declare S = sphere { 1e25, 1 }\nunion { object { S } sphere { 0, 1 } scale 1e6 }",
         "union: after this scale, the farthest world coordinate", 38},
        {"light_source { 0, rgb 1 translate 1e31 }",
         "light_source: after this translate, a coordinate of the light's position is 1e+31", 25},
    };
    for (const Case& c : cases) {
        INFO(c.body);
        Run r = Eval(c.body);
        CHECK(r.result.errors == 1);
        INFO(r.errors);
        CHECK(r.errors.find(c.message) != std::string::npos);
        CHECK((r.errors.find("nsc limits geometry to magnitudes of 1e+30") != std::string::npos ||
               r.errors.find("1e-30") != std::string::npos));
        int line = c.body.find('\n') == std::string::npos ? 1 : 2;
        CHECK(r.errors.find("test.nsc:" + std::to_string(line) + ":" + std::to_string(c.column) +
                            ": error: ") == 0);
    }
}

TEST_CASE("geometry at the magnitude limit is accepted unchanged", "[lang][numbers]") {
    Run r = Eval(
        "sphere { 0, 1e30 }\n"
        "sphere { 0, 1e30 scale 1e-30 }\n"
        "nurbs_patch { order <2,2> size <2,2> u_knots { -1e30, -1e30, 1e30, 1e30 }\n"
        "  points { <-1e30,0,0,1e-30> <1e30,0,0,1e30> <0,1e30,0> <1e30,1e30,0> } }\n"
        "torus { 1e30, 1 }\n");
    REQUIRE(r.errors.empty());
    const auto& objects = r.Scene().objects;
    REQUIRE(objects.size() == 4);
    CHECK(std::get<scene::Sphere>(objects[0].shape).radius == 1e30);
    CHECK(objects[1].worldFromObject[0][0] == 1e-30);
    const auto& n = std::get<scene::NurbsPatch>(objects[2].shape);
    CHECK(n.knotsU.front() == -1e30);
    CHECK(n.points[0].w == 1e-30);
    CHECK(n.points[1].w == 1e30);
}

TEST_CASE("nurbs_patch order and size out of range name the limit", "[lang][numbers][nurbs]") {
    const std::string pts = " points { <0,0,0> <1,0,0> <0,1,0> <1,1,0> } }";
    Run big = Eval("nurbs_patch { order <2,2> size <2000000000, 2000000000>" + pts);
    CHECK(big.errors.find("size <2000000000, 2000000000> is too large: a patch may have at most "
                          "40000000 control points (NU*NV)") != std::string::npos);
    CHECK(big.errors.find("whole numbers") == std::string::npos);
    Run huge = Eval("nurbs_patch { order <2,2> size <1e300, 2>" + pts);
    CHECK(huge.errors.find("is too large") != std::string::npos);
    Run order = Eval("nurbs_patch { order <2000000000, 2> size <2,2>" + pts);
    CHECK(order.errors.find("order <2000000000, 2> out of range (each must be 2 to 16)") !=
          std::string::npos);
}

TEST_CASE("built-ins without a finite value are errors; overflow is inf", "[lang][numbers]") {
    struct Case {
        std::string expr, message;
    };
    std::vector<Case> errors = {
        {"pow(0, -1)", "pow(0, -1): 0 to a negative power is infinite"},
        {"pow(0, -0.5)", "0 to a negative power is infinite"},
        {"pow(0, 0)", "pow(0, 0) is undefined"},
        {"pow(-8, 1/3)", "a negative number to a fractional power is not a real number"},
        {"mod(1, 0)", "mod(1, 0) divides by zero"},
        {"div(1, 0)", "div(1, 0) divides by zero"},
        {"atan2(0, 0)", "atan2(0, 0) has no angle"},
        {"ln(0)", "argument of 'ln' is outside its domain"},
        {"sqrt(-1)", "argument of 'sqrt' is outside its domain"},
        {"acos(2)", "argument of 'acos' is outside its domain"},
        {"val(\"nan\")", "val(\"nan\") is not a finite number"},
        {"val(\"1e999\")", "val(\"1e999\") is not a finite number"},
        {"bitwise_or(1, 1e300*1e300)", "bitwise_or: inf is outside the range of 64-bit integers"},
    };
    for (const Case& c : errors) {
        INFO(c.expr);
        Run r = Eval("#declare A = " + c.expr + ";");
        CHECK(r.result.errors == 1);
        CHECK(r.errors.find(c.message) != std::string::npos);
        CHECK(r.errors.find("test.nsc:1:") == 0);
    }
    Run fine = Eval(
        "#debug concat(str(pow(-2,3),0,0), \" \", str(pow(0,2),0,0), \" \", "
        "str(mod(7,-3),0,0), \" \", str(exp(1000),0,0), \" \", "
        "str(vlength(<3e200,4e200,0>)/1e200,0,3), \"\\n\")");
    CHECK(fine.errors.empty());
    CHECK(fine.debug == "-8 0 1 inf 5.000\n");
}

TEST_CASE("division by zero warns and gives +inf whatever the numerator, as POV-Ray",
          "[lang][numbers]") {
    Run r = Eval(
        "#debug concat(str(-1/0,0,0), \" \", str(0/0,0,0), \" \", "
        "str((<1,0,-1>/0).z,0,0), \"\\n\")");
    CHECK(r.errors.empty());
    CHECK(r.debug == "inf inf inf\n");
    CHECK(r.warnings.find("division by zero") != std::string::npos);
}

TEST_CASE("transforms that cannot be undone in doubles are located errors", "[lang][numbers]") {
    Run sub = Eval("sphere { 0, 1 scale <1, 1e-320, 1> }");
    CHECK(sub.errors.find("test.nsc:1:21: error: scale by 9.99989e-321 cannot be undone") == 0);
    Run block = Eval("#declare T = transform { scale 1e100 scale 1e100 };");
    CHECK(block.errors.find("test.nsc:1:38: error: transform: with this step the transform "
                            "overflows a double") == 0);
    Run pigment = Eval("#declare P = pigment { checker scale 1e200 };");
    CHECK(pigment.errors.find("test.nsc:1:32: error: pigment: this scale cannot be undone") == 0);
    // scale 0 stays POV-Ray's: a warning, and the factor becomes 1.
    Run zero = Eval("sphere { 0, 1 scale <0, 2, 2> }");
    CHECK(zero.errors.empty());
    CHECK(zero.warnings.find("scale by 0 changed to 1") != std::string::npos);
}

TEST_CASE("#default sets what later textures and objects start from, as POV-Ray", "[lang]") {
    Run r = Eval(
        "sphere { 0, 1 }\n"
        "#default { finish { ambient 0.3 } }\n"
        "#default { pigment { rgb <1, 0, 0> } }\n"
        "sphere { 0, 1 }\n"
        "sphere { 0, 1 pigment { rgb <0, 0, 1> } }\n"
        "#default { texture { pigment { rgb <0, 1, 0> } } normal { bumps 0.5 } }\n"
        "sphere { 0, 1 }\n"
        "sphere { 0, 1 finish { diffuse 0.9 } }\n");
    REQUIRE(r.errors.empty());
    const auto& objects = r.Scene().objects;
    REQUIRE(objects.size() == 5);
    auto colour = [&](std::size_t i) {
        const scene::Color& c = objects[i].texture.pigment.color1;
        return glm::dvec3(c.r, c.g, c.b);
    };
    // Before any #default: POV-Ray's black pigment and finish.
    CheckVec(colour(0), {0, 0, 0});
    CHECK(objects[0].texture.finish.ambient.r == Approx(0.1));
    // The default pigment and finish; an object's own pigment keeps the default finish.
    CheckVec(colour(1), {1, 0, 0});
    CHECK(objects[1].texture.finish.ambient.r == Approx(0.3));
    CheckVec(colour(2), {0, 0, 1});
    CHECK(objects[2].texture.finish.ambient.r == Approx(0.3));
    // A default texture starts from the default before it (its finish stays); a finish of the
    // object's own starts from the default finish.
    CheckVec(colour(3), {0, 1, 0});
    CHECK(objects[3].texture.finish.ambient.r == Approx(0.3));
    CHECK(objects[4].texture.finish.ambient.r == Approx(0.3));
    CHECK(objects[4].texture.finish.diffuse == Approx(0.9));
    // The default normal reaches the objects after it, not those before.
    CHECK_FALSE(objects[2].texture.normal.has_value());
    REQUIRE(objects[3].texture.normal.has_value());
    CHECK(objects[3].texture.normal->kind == scene::Normal::Kind::Bumps);
    CHECK(objects[4].texture.normal->amount == Approx(0.5));
    CHECK(r.warnings.find("normal") == std::string::npos);
}

TEST_CASE("normal { } is read as POV-Ray reads it", "[lang]") {
    using NK = scene::Normal::Kind;
    Run r = Eval(
        "#declare N = normal { bumps 0.3 scale 2 }\n"
        "sphere { 0, 1 normal { N 0.7 } }\n"
        "sphere { 0, 1 texture { normal { dents, 0.8 bump_size 0.25 } } }\n"
        "sphere { 0, 1 normal { quilted control0 0.2 control1 0.9 } }\n"
        "sphere { 0, 1 normal { gradient x 0.6 accuracy 0.01 slope_map { [0 <0, 1>] [1 1] } } }\n"
        "sphere { 0, 1 normal { leopard normal_map { [0 N] [0.5 ripples 2 frequency 3] } "
        "no_bump_scale } }\n"
        "sphere { 0, 1 normal { checker normal { wrinkles } normal { waves 0.1 } } }\n"
        "sphere { 0, 1 normal { granite scale 0.5 } scale 4 translate x }\n");
    REQUIRE(r.errors.empty());
    const auto& o = r.Scene().objects;
    REQUIRE(o.size() == 7);
    for (const auto& obj : o) REQUIRE(obj.texture.normal.has_value());
    // A declared normal, its amount replaced by the number after it; its transform kept.
    CHECK(o[0].texture.normal->kind == NK::Bumps);
    CHECK(o[0].texture.normal->amount == Approx(0.7));
    CHECK(o[0].texture.normal->patternFromWorld[0][0] == Approx(0.5));
    // bump_size after the amount wins; single precision.
    CHECK(o[1].texture.normal->kind == NK::Dents);
    CHECK(o[1].texture.normal->amount == static_cast<float>(0.25));
    CHECK(o[2].texture.normal->kind == NK::Quilted);
    CHECK(o[2].texture.normal->control0 == Approx(0.2));
    CHECK(o[2].texture.normal->control1 == Approx(0.9));
    const scene::Normal& g = *o[3].texture.normal;
    CHECK(g.kind == NK::Pattern);
    CHECK(g.pattern.kind == scene::Pattern::Kind::Gradient);
    CHECK(g.amount == static_cast<float>(0.6));
    CHECK(g.accuracy == static_cast<float>(0.01));
    REQUIRE(g.slopeMap.size() == 2);
    CHECK(g.slopeMap[0].slope == Approx(1.0));
    CHECK(g.slopeMap[1].height == Approx(1.0));  // a float is both height and slope
    CHECK(g.slopeMap[1].slope == Approx(1.0));
    // normal_map entries: a declared normal and a normal body; no_bump_scale goes to the first.
    const scene::Normal& m = *o[4].texture.normal;
    REQUIRE(m.normalMap.size() == 2);
    CHECK(m.normalMap[0].normal->kind == NK::Bumps);
    CHECK(m.normalMap[0].normal->noBumpScale);
    CHECK(m.normalMap[1].value == Approx(0.5));
    CHECK(m.normalMap[1].normal->kind == NK::Ripples);
    CHECK(m.normalMap[1].normal->amount == Approx(2.0));
    CHECK_FALSE(m.normalMap[1].normal->noBumpScale);
    // A block pattern's list of normals is its map, entries 0 and 1.
    const scene::Normal& c = *o[5].texture.normal;
    REQUIRE(c.normalMap.size() == 2);
    CHECK(c.normalMap[1].value == Approx(1.0));
    CHECK(c.normalMap[1].normal->kind == NK::Waves);
    // The object's transforms move its normal: world x = 1 + 4 * 0.5 * pattern x.
    const glm::dvec3 p = glm::dvec3(o[6].texture.normal->patternFromWorld * glm::dvec4(3, 0, 0, 1));
    CheckVec(p, {1, 0, 0});
}

TEST_CASE("dump shows a normal only where there is one", "[lang]") {
    Run r = Eval(
        "sphere { 0, 1 normal { granite 0.4 slope_map { [0 0] [1 1] } } }\n"
        "sphere { 0, 1 }\n");
    REQUIRE(r.errors.empty());
    const std::string text = lang::DumpScene(r.Scene(), false);
    CHECK(text.find("normal { kind granite amount 0.40000000596046448") != std::string::npos);
    CHECK(text.find("slope_map 2") != std::string::npos);
    CHECK(text.find("normal {") == text.rfind("normal {"));  // the second sphere has none
    CHECK(lang::DumpScene(r.Scene(), true).find("\"normal\": {\"kind\": \"granite\"") !=
          std::string::npos);
}

TEST_CASE("#declare deprecated warns at each use, or at the first with once", "[lang]") {
    Run r = Eval(
        "#declare deprecated once \"use New\" Old = 1;\n"
        "#declare deprecated \"loud\" Loud = 2;\n"
        "#declare A = Old + Old + Old;\n"
        "#declare B = Loud + Loud;\n"
        "#declare Old = 5;\n"  // declared again without the mark: no more warnings
        "#declare C = Old;\n");
    REQUIRE(r.errors.empty());
    auto count = [&](const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = r.warnings.find(what); at != std::string::npos;
             at = r.warnings.find(what, at + 1))
            ++n;
        return n;
    };
    CHECK(count("use New") == 1);
    CHECK(count("loud") == 2);
    CHECK(r.warnings.find("test.nsc:3:") != std::string::npos);  // located at the use
}

TEST_CASE("pattern pigments: the pattern, its modifiers, its colour map and transforms", "[lang]") {
    Run r = Eval(
        "#declare M = colour_map { [0 rgb 1] [0.5 0.8 color red 1 color blue 0.4] }\n"
        "sphere { 0, 1 pigment { marble turbulence 0.3 octaves 4 color_map { M } scale 2 }\n"
        "  translate x }\n"
        "sphere { 0, 1 pigment { hexagon rgb 1 rgb 0.5 } }\n"
        "sphere { 0, 1 pigment { checker rgb 1 rgb 0 turbulence 0.2 } }\n"
        "sphere { 0, 1 pigment { checker rgb <1, 0, 0> } }\n"
        "sphere { 0, 1 pigment { bozo } }\n");
    REQUIRE(r.errors.empty());
    CHECK(r.warnings.empty());
    const auto& objects = r.Scene().objects;
    REQUIRE(objects.size() == 5);
    const scene::Pigment& marble = objects[0].texture.pigment;
    CHECK(marble.kind == scene::Pigment::Kind::Pattern);
    CHECK(marble.pattern.kind == scene::Pattern::Kind::Marble);
    CHECK(marble.pattern.wave == scene::Pattern::Wave::Triangle);
    CHECK(marble.pattern.hasTurbulence);
    CHECK(marble.pattern.turbulence.y == 0.3);
    CHECK(marble.pattern.octaves == 4);
    REQUIRE(marble.colorMap.size() == 3);
    CHECK(marble.colorMap[1].value == 0.5);
    CHECK(marble.colorMap[1].color.r == 1);
    CHECK(marble.colorMap[2].value == 0.8);
    CHECK(marble.colorMap[2].color.b == 0.4);
    // Scaled by 2, then moved with the object: the point x = 3 is pattern space's 1.
    CheckVec(glm::dvec3(marble.patternFromWorld * glm::dvec4(3, 0, 0, 1)), {1, 0, 0});
    const scene::Pigment& hexagon = objects[1].texture.pigment;
    CHECK(hexagon.kind == scene::Pigment::Kind::Pattern);
    REQUIRE(hexagon.colorMap.size() == 3);  // the third is POV-Ray's default, red
    CHECK(hexagon.colorMap[1].color.g == 0.5);
    CHECK(hexagon.colorMap[2].color.r == 1);
    CHECK(hexagon.colorMap[2].value == 2);
    const scene::Pigment& turbulent = objects[2].texture.pigment;
    CHECK(turbulent.kind == scene::Pigment::Kind::Pattern);
    CHECK(turbulent.pattern.kind == scene::Pattern::Kind::Checker);
    REQUIRE(turbulent.colorMap.size() == 2);
    CHECK(turbulent.colorMap[1].color.r == 0);
    const scene::Pigment& checker = objects[3].texture.pigment;
    CHECK(checker.kind == scene::Pigment::Kind::Checker);
    CHECK(checker.color2.g == 1);                        // the second colour: POV-Ray's green
    CHECK(objects[4].texture.pigment.colorMap.empty());  // the default map, at render time
}

namespace {

// A renderer stand-in: answers EvalPigment with the point it was asked about.
class PigmentQueries final : public scene::SceneQueries {
  public:
    explicit PigmentQueries(int* noiseGenerator) : noiseGenerator_(noiseGenerator) {}
    Handle Add(const scene::Object&) override { return 0; }
    TraceHit Trace(Handle, const glm::dvec3&, const glm::dvec3&) override { return {}; }
    bool Inside(Handle, const glm::dvec3&) override { return false; }
    void Extent(Handle, glm::dvec3*, glm::dvec3*) override {}
    scene::Color EvalPigment(const scene::Pigment& p, const glm::dvec3& at) override {
        *noiseGenerator_ = p.pattern.noiseGenerator;
        return {at.x, at.y, at.z, p.kind == scene::Pigment::Kind::Pattern ? 1.0 : 0.0, 0.5};
    }

  private:
    int* noiseGenerator_;
};

}  // namespace

TEST_CASE("function { pigment { } } is a colour function the renderer answers", "[lang]") {
    const std::string text =
        "global_settings { noise_generator 3 }\n"
        "#declare F = function { pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } } }\n"
        "#declare C = F(1, 2, 3);\n"
        "#debug concat(vstr(5, C, \",\", 0, 1), \"\\n\")\n";
    int noiseGenerator = -1;
    lang::Options options;
    options.sceneQueries = [&] { return std::make_unique<PigmentQueries>(&noiseGenerator); };
    Run r = Eval(text, options);
    REQUIRE(r.errors.empty());
    CHECK(r.debug == "1.0,2.0,3.0,1.0,0.5\n");
    CHECK(noiseGenerator == 3);  // global_settings' generator, filled in for the pattern
    Run without = Eval(text);
    CHECK(without.errors.find("a pigment function needs the renderer") != std::string::npos);
}
