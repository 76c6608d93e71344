#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>

#include "renderer/math/rng.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/cone.h"
#include "renderer/shapes/csg.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/sphere.h"
#include "renderer/shapes/torus.h"

using namespace nsc;
using namespace nsc::shapes;
using Op = scene::Csg::Op;

namespace {

const Material kMaterial;

std::unique_ptr<Primitive> Sphere(glm::dvec3 c, double r, bool inverse = false) {
    return std::make_unique<TransformedPrimitive>(std::make_unique<SphereShape>(c, r),
                                                  math::Transform(), &kMaterial, 0, inverse);
}

std::unique_ptr<CsgPrimitive> TwoSpheres(Op op, bool inverse = false) {
    std::vector<std::unique_ptr<Primitive>> kids;
    kids.push_back(Sphere({-0.5, 0, 0}, 1));
    kids.push_back(Sphere({0.5, 0, 0}, 1));
    return std::make_unique<CsgPrimitive>(op, std::move(kids), inverse);
}

std::vector<double> Crossings(const Primitive& p, const math::Ray& ray) {
    std::vector<SurfaceHit> hits;
    p.IntersectAll(ray, 0, math::kInfinity, hits);
    std::vector<double> ts;
    for (const auto& h : hits) ts.push_back(h.t);
    std::sort(ts.begin(), ts.end());
    return ts;
}

}  // namespace

// Two unit spheres centred at x = -0.5 and 0.5; a ray along x from x = -5 crosses the spheres
// at x = -1.5, 0.5 (left) and -0.5, 1.5 (right).
TEST_CASE("CSG along the axis of two overlapping spheres", "[csg]") {
    math::Ray ray{{-5, 0, 0}, {1, 0, 0}};
    auto approx = [](std::vector<double> got, std::vector<double> want) {
        REQUIRE(got.size() == want.size());
        for (size_t i = 0; i < got.size(); ++i) REQUIRE(got[i] == Approx(want[i]));
    };
    approx(Crossings(*TwoSpheres(Op::Union), ray), {3.5, 4.5, 5.5, 6.5});  // inner surfaces stay
    approx(Crossings(*TwoSpheres(Op::Merge), ray), {3.5, 6.5});
    approx(Crossings(*TwoSpheres(Op::Intersection), ray), {4.5, 5.5});
    approx(Crossings(*TwoSpheres(Op::Difference), ray), {3.5, 4.5});

    SurfaceHit h;
    auto diff = TwoSpheres(Op::Difference);
    REQUIRE(diff->Intersect(ray, 0, math::kInfinity, &h));
    REQUIRE(h.t == Approx(3.5));
    REQUIRE(diff->Intersect(ray, 4, math::kInfinity, &h));
    REQUIRE(h.t == Approx(4.5));
    // The cut face belongs to the right sphere, whose own normal there is -x; it points out of
    // the difference, toward +x.
    REQUIRE(h.ng.x == Approx(1));
}

TEST_CASE("CSG inside tests follow the operation", "[csg]") {
    glm::dvec3 left(-1.2, 0, 0), middle(0, 0, 0), right(1.2, 0, 0), outside(0, 3, 0);
    auto u = TwoSpheres(Op::Union);
    auto i = TwoSpheres(Op::Intersection);
    auto d = TwoSpheres(Op::Difference);
    REQUIRE(u->Inside(left));
    REQUIRE(u->Inside(right));
    REQUIRE_FALSE(u->Inside(outside));
    REQUIRE(i->Inside(middle));
    REQUIRE_FALSE(i->Inside(left));
    REQUIRE(d->Inside(left));
    REQUIRE_FALSE(d->Inside(middle));
    REQUIRE_FALSE(d->Inside(right));
    auto inv = TwoSpheres(Op::Union, true);
    REQUIRE(inv->Inside(outside));
    REQUIRE_FALSE(inv->Inside(left));
}

TEST_CASE("CSG bounds: intersection clips, difference stays in the first child", "[csg]") {
    auto i = TwoSpheres(Op::Intersection);
    REQUIRE(i->WorldBounds().min.x == Approx(-0.5));
    REQUIRE(i->WorldBounds().max.x == Approx(0.5));
    auto d = TwoSpheres(Op::Difference);
    REQUIRE(d->WorldBounds().max.x == Approx(0.5));
    REQUIRE(d->WorldBounds().min.x == Approx(-1.5));
    // Intersection with an inverted sphere (= difference): not clipped by the hole's bounds.
    std::vector<std::unique_ptr<Primitive>> kids;
    kids.push_back(Sphere({-0.5, 0, 0}, 1));
    kids.push_back(Sphere({0.5, 0, 0}, 1, true));
    CsgPrimitive same(Op::Intersection, std::move(kids), false);
    REQUIRE(same.WorldBounds().min.x == Approx(-1.5));
    math::Ray ray{{-5, 0, 0}, {1, 0, 0}};
    auto a = Crossings(same, ray), b = Crossings(*d, ray);
    REQUIRE(a.size() == b.size());
    for (size_t k = 0; k < a.size(); ++k) REQUIRE(a[k] == Approx(b[k]));
}

TEST_CASE("CSG property loop: merge crossings are on the union's boundary", "[csg]") {
    for (int seed = 0; seed < 300; ++seed) {
        math::Rng rng(seed);
        std::vector<std::unique_ptr<Primitive>> kids;
        std::vector<std::pair<glm::dvec3, double>> spheres;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 c(rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1, rng.Uniform() * 2 - 1);
            double r = 0.4 + rng.Uniform();
            spheres.push_back({c, r});
            kids.push_back(Sphere(c, r));
        }
        CsgPrimitive merge(Op::Merge, std::move(kids), false);
        math::Ray ray{{rng.Uniform() - 0.5, rng.Uniform() - 0.5, -6},
                      {rng.Uniform() * 0.2 - 0.1, rng.Uniform() * 0.2 - 0.1, 1}};
        std::vector<SurfaceHit> hits;
        merge.IntersectAll(ray, 0, math::kInfinity, hits);
        REQUIRE(hits.size() % 2 == 0);  // a closed solid is entered and left
        for (const auto& h : hits) {
            int insideCount = 0;
            for (auto& [c, r] : spheres)
                if (glm::length(h.p - c) < r - 1e-9) ++insideCount;
            REQUIRE(insideCount == 0);
            // Just off the surface along the normal is outside, just behind it inside.
            REQUIRE_FALSE(merge.Inside(h.p + 1e-6 * h.ng));
            REQUIRE(merge.Inside(h.p - 1e-6 * h.ng));
        }
    }
}
