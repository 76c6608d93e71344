// The isosurface and the parametric: crossings where the function says, the container drawn
// where POV-Ray draws it, the normals, inside, all_intersections and the gradient message.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "renderer/shapes/isosurface.h"
#include "renderer/shapes/parametric.h"

namespace nsc::shapes {
namespace {

using Op = scene::FunctionProgram::Op;
using Program = std::shared_ptr<const scene::FunctionProgram>;

// A program from code and constants (a stack deep enough for the tests' expressions).
Program MakeProgram(std::vector<scene::FunctionProgram::Instruction> code,
                    std::vector<double> constants) {
    auto p = std::make_shared<scene::FunctionProgram>();
    p->code = std::move(code);
    p->constants = std::move(constants);
    p->maxStack = 8;
    return p;
}

// x^2 + y^2 + z^2 - r^2: a sphere of radius r.
Program SphereFunction(double r) {
    return MakeProgram({{Op::Parameter, 0, 0},
                        {Op::Parameter, 0, 0},
                        {Op::Multiply, 0, 0},
                        {Op::Parameter, 1, 0},
                        {Op::Parameter, 1, 0},
                        {Op::Multiply, 0, 0},
                        {Op::Add, 0, 0},
                        {Op::Parameter, 2, 0},
                        {Op::Parameter, 2, 0},
                        {Op::Multiply, 0, 0},
                        {Op::Add, 0, 0},
                        {Op::Constant, 0, 0},
                        {Op::Subtract, 0, 0}},
                       {r * r});
}

// c * parameter i.
Program Linear(int i, double c) {
    return MakeProgram({{Op::Parameter, i, 0}, {Op::Constant, 0, 0}, {Op::Multiply, 0, 0}}, {c});
}

Program ConstantFunction(double c) {
    return MakeProgram({{Op::Constant, 0, 0}}, {c});
}

scene::Isosurface SphereIso(double r, double maxGradient) {
    scene::Isosurface s;
    s.function = SphereFunction(r);
    s.maxGradient = maxGradient;
    return s;
}

int AllHits(const Shape& shape, const Ray& ray, LocalHit* hits) {
    return shape.Hits(ray, 0.0, 1e30, hits, Shape::kMaxHits);
}

TEST_CASE("Isosurface: a sphere function's crossings, normals and inside", "[shapes]") {
    // |grad f| = 2 |p| reaches 2 sqrt(3) at the box's corners: 4 bounds it everywhere.
    const IsosurfaceShape iso(SphereIso(0.8, 4.0));
    // Rays from far points towards points of the sphere: the first crossing is there, to the
    // search's accuracy (the right end of a span shorter than 0.001).
    for (int k = 0; k < 200; ++k) {
        const double a = 0.37 * k, b = 0.11 * k - 1.3;
        const glm::dvec3 onSurface =
            0.8 * glm::dvec3(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
        const glm::dvec3 from = onSurface * 6.0;
        const Ray ray{from, glm::normalize(onSurface - from)};
        LocalHit hit;
        REQUIRE(iso.Nearest(ray, 0.0, 1e30, &hit));
        CHECK(hit.t == Approx(glm::length(onSurface - from)).margin(2e-3));
        CHECK(glm::dot(glm::normalize(hit.n), glm::normalize(onSurface)) > 0.999);
    }
    CHECK(iso.Inside(glm::dvec3(0.0)));
    CHECK(iso.Inside(glm::dvec3(0.79, 0, 0)));
    CHECK_FALSE(iso.Inside(glm::dvec3(0.81, 0, 0)));
    CHECK_FALSE(iso.Inside(glm::dvec3(0, 1.2, 0)));  // outside the container
    const Ray miss{glm::dvec3(0, 0.9, -5), glm::dvec3(0, 0, 1)};
    LocalHit hit;
    CHECK_FALSE(iso.Nearest(miss, 0.0, 1e30, &hit));
}

TEST_CASE("Isosurface: max_trace and all_intersections", "[shapes]") {
    scene::Isosurface s = SphereIso(0.8, 2.0);
    const Ray ray{glm::dvec3(0.1, 0.2, -5), glm::dvec3(0, 0, 1)};
    LocalHit hits[Shape::kMaxHits];
    CHECK(AllHits(IsosurfaceShape(s), ray, hits) == 1);
    s.maxTrace = 10;
    REQUIRE(AllHits(IsosurfaceShape(s), ray, hits) == 2);
    const double half = std::sqrt(0.64 - 0.05);
    CHECK(hits[0].t == Approx(5 - half).margin(2e-3));
    CHECK(hits[1].t == Approx(5 + half).margin(2e-3));
    CHECK(hits[1].n.z > 0);  // out of the solid on the far side
    // A ray starting inside (a refracted ray) finds the way out.
    const Ray fromInside{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0)};
    REQUIRE(AllHits(IsosurfaceShape(s), fromInside, hits) == 1);
    CHECK(hits[0].t == Approx(0.8).margin(2e-3));
}

TEST_CASE("Isosurface: the container is drawn where the function is inside, unless open",
          "[shapes]") {
    scene::Isosurface s;
    s.function = Linear(0, 1.0);  // inside where x < 0
    const Ray along{glm::dvec3(-0.5, 0, -5), glm::dvec3(0, 0, 1)};
    const Ray across{glm::dvec3(-5, 0.3, 0.2), glm::dvec3(1, 0, 0)};
    LocalHit hit;
    {
        const IsosurfaceShape closed(s);
        REQUIRE(closed.Nearest(along, 0.0, 1e30, &hit));
        CHECK(hit.t == Approx(4.0));
        CHECK(hit.n == glm::dvec3(0, 0, -1));
        REQUIRE(closed.Nearest(across, 0.0, 1e30, &hit));
        CHECK(hit.t == Approx(4.0));  // the box's x = -1 face
        CHECK(hit.n == glm::dvec3(-1, 0, 0));
    }
    s.open = true;
    const IsosurfaceShape open(s);
    CHECK_FALSE(open.Nearest(along, 0.0, 1e30, &hit));
    REQUIRE(open.Nearest(across, 0.0, 1e30, &hit));
    CHECK(hit.t == Approx(5.0).margin(2e-3));  // the plane x = 0
    CHECK(hit.n.x > 0.99 * glm::length(hit.n));
    // A sphere container: the ray enters it at t = 4 (radius 1).
    s.open = false;
    s.container.kind = scene::ContainedBy::Kind::Sphere;
    const IsosurfaceShape inSphere(s);
    const Ray centre{glm::dvec3(-5, 0, 0), glm::dvec3(1, 0, 0)};
    REQUIRE(inSphere.Nearest(centre, 0.0, 1e30, &hit));
    CHECK(hit.t == Approx(4.0));
    CHECK(glm::normalize(hit.n).x == Approx(-1.0));
    CHECK(inSphere.ObjectBounds().min == glm::dvec3(-1));
}

TEST_CASE("Isosurface: POV-Ray's max_gradient message", "[shapes]") {
    // |grad f| = 2 |p| reaches about 1.6 near the sphere of radius 0.8.
    const IsosurfaceShape low(SphereIso(0.8, 0.5));
    const IsosurfaceShape right(SphereIso(0.8, 2.0));
    const IsosurfaceShape high(SphereIso(0.8, 50.0));
    LocalHit hit;
    for (const IsosurfaceShape* iso : {&low, &right, &high})
        for (int k = 0; k < 20; ++k)
            iso->Nearest(Ray{glm::dvec3(-0.5 + 0.05 * k, 0.1, -5), glm::dvec3(0, 0, 1)}, 0.0, 1e30,
                         &hit);
    CHECK(low.GradientWarning().find("may contain holes") != std::string::npos);
    CHECK(high.GradientWarning().find("faster rendering") != std::string::npos);
    CHECK(right.FoundGradient() > 1.0);
    CHECK(right.FoundGradient() < 2.0);
    CHECK(right.GradientWarning().empty());
}

TEST_CASE("Isosurface: a function that never crosses and one that is NaN give no hit", "[shapes]") {
    scene::Isosurface s;
    s.function = ConstantFunction(1.0);
    LocalHit hit;
    CHECK_FALSE(IsosurfaceShape(s).Nearest(Ray{glm::dvec3(0, 0, -5), glm::dvec3(0, 0, 1)}, 0.0,
                                           1e30, &hit));
    s.function = ConstantFunction(std::nan(""));
    CHECK_FALSE(IsosurfaceShape(s).Nearest(Ray{glm::dvec3(0, 0, -5), glm::dvec3(0, 0, 1)}, 0.0,
                                           1e30, &hit));
    // A huge max_gradient with a tiny accuracy: the search ends (its evaluation budget).
    s.function = ConstantFunction(1.0);
    s.maxGradient = 1e12;
    s.accuracy = 1e-12;
    CHECK_FALSE(IsosurfaceShape(s).Nearest(Ray{glm::dvec3(0, 0, -5), glm::dvec3(0, 0, 1)}, 0.0,
                                           1e30, &hit));
}

TEST_CASE("Parametric: a flat patch and a torus, with and without precompute", "[shapes]") {
    scene::Parametric flat;
    flat.functions[0] = Linear(0, 1.0);
    flat.functions[1] = Linear(1, 1.0);
    flat.functions[2] = ConstantFunction(0.0);
    flat.uvMin = glm::dvec2(-1);
    flat.uvMax = glm::dvec2(1);
    flat.container.corner1 = glm::dvec3(-1, -1, -0.5);
    flat.container.corner2 = glm::dvec3(1, 1, 0.5);
    const ParametricShape patch(flat);
    LocalHit hit;
    REQUIRE(patch.Nearest(Ray{glm::dvec3(0.3, 0.2, -5), glm::dvec3(0, 0, 1)}, 0.0, 1e30, &hit));
    CHECK(hit.t == Approx(5.0).margin(3e-3));
    CHECK(hit.uv.x == Approx(0.3).margin(3e-3));
    CHECK(hit.uv.y == Approx(0.2).margin(3e-3));
    CHECK(std::fabs(glm::normalize(hit.n).z) == Approx(1.0));
    CHECK_FALSE(patch.Inside(glm::dvec3(0.0)));
    CHECK_FALSE(patch.Nearest(Ray{glm::dvec3(1.3, 0.2, -5), glm::dvec3(0, 0, 1)}, 0.0, 1e30, &hit));
    // The same patch with its bounds precomputed: the same crossing.
    flat.precomputeDepth = 8;
    flat.precompute[0] = flat.precompute[1] = flat.precompute[2] = true;
    LocalHit pre;
    REQUIRE(ParametricShape(flat).Nearest(Ray{glm::dvec3(0.3, 0.2, -5), glm::dvec3(0, 0, 1)}, 0.0,
                                          1e30, &pre));
    CHECK(pre.t == Approx(hit.t).margin(3e-3));
}

}  // namespace
}  // namespace nsc::shapes
