// trimmed_by read into the scene description: curves as given, defaults, orientation head to
// tail, and the dump's fields.
#include <catch2/catch.hpp>

#include "lang/build/shape_table.h"
#include "lang/lang.h"

using namespace nsc;

namespace {

scene::NurbsPatch ReadPatch(const std::string& trim) {
    std::string errs;
    lang::Result r = lang::EvaluateString(
        "nurbs_patch { order <2, 2> size <2, 2> u_knots { 0, 0, 2, 2 }\n"
        "  points { <0,0,0> <1,0,0> <0,1,0> <1,1,0> }\n" +
            trim + "\n}\n",
        "test.nsc", {}, [&](const lang::Diagnostic& d) {
            if (d.severity == lang::Diagnostic::Severity::Error) errs += d.text;
        });
    INFO(errs);
    REQUIRE(errs.empty());
    REQUIRE(r.scene);
    REQUIRE(r.scene->objects.size() == 1);
    return std::get<scene::NurbsPatch>(r.scene->objects[0].shape);
}

}  // namespace

TEST_CASE("trimmed_by: loops and curves reach the description", "[lang][nurbs]") {
    const scene::NurbsPatch p = ReadPatch(
        "trimmed_by {\n"
        "  loop { nurbs_curve { order 2 points { <0,0> <2,0> <2,1> <0,1> <0,0> } } }\n"
        "  loop { nurbs_curve { order 3 points { <0.5,0.2> <1,0.5,2> <0.5,0.8> } }\n"
        "         nurbs_curve { order 2 points { <0.5,0.2> <0.5,0.8> } } }\n"
        "}");
    REQUIRE(p.trimLoops.size() == 2);
    REQUIRE(p.trimLoops[0].curves.size() == 1);
    const auto& c0 = p.trimLoops[0].curves[0];
    CHECK(c0.order == 2);
    CHECK(c0.knots == std::vector<double>{0, 0, 0.25, 0.5, 0.75, 1, 1});  // clamped uniform
    CHECK(c0.points[2] == glm::dvec3(2, 1, 1));                           // weight 1
    const auto& loop = p.trimLoops[1].curves;
    REQUIRE(loop.size() == 2);
    CHECK(loop[0].points[1] == glm::dvec3(1, 0.5, 2));  // <u, v, w>: not premultiplied
    // The second curve ran from the first one's start: it is turned to run head to tail.
    CHECK(loop[1].points.front() == glm::dvec3(0.5, 0.8, 1));
    CHECK(loop[1].points.back() == glm::dvec3(0.5, 0.2, 1));
    CHECK(loop[1].knots == std::vector<double>{0, 0, 1, 1});
    scene::Shape shape = p;
    std::size_t loops = 0, curves = 0;
    for (const lang::ShapeField& f : lang::ShapeFields(shape)) {
        if (std::string(f.name) == "trim_loops") loops = std::get<std::size_t>(f.value);
        if (std::string(f.name) == "trim_curves") curves = std::get<std::size_t>(f.value);
    }
    CHECK(loops == 2);
    CHECK(curves == 3);
}

TEST_CASE("trimmed_by: an untrimmed patch has no trim fields", "[lang][nurbs]") {
    scene::Shape shape = ReadPatch("");
    for (const lang::ShapeField& f : lang::ShapeFields(shape))
        CHECK(std::string(f.name).rfind("trim_", 0) != 0);
}
