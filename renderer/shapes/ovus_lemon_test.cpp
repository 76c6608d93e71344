// ovus and lemon: crossings on the surface with its normal, inside and outside, rays along the
// axis and through the joins of their pieces, POV-Ray's placement of the spindle.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/lemon.h"
#include "renderer/shapes/ovus.h"
#include "renderer/shapes/shape_test_support.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

using testing::RandomUnit;

// Every crossing of random rays through the shape's box lies where Inside changes, with the
// normal pointing from inside to outside; the crossings alternate in and out.
void CheckCrossings(const Shape& s, std::uint64_t seed) {
    math::Rng rng(seed);
    const Bounds3 b = s.ObjectBounds();
    const glm::dvec3 centre = (b.min + b.max) * 0.5;
    const double size = glm::length(b.max - b.min);
    int crossings = 0;
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 target = centre + 0.4 * size * RandomUnit(rng) * rng.Uniform();
        const glm::dvec3 d = RandomUnit(rng);
        const Ray ray{target - 2 * size * d, d * 1.5};
        LocalHit hits[Shape::kMaxHits];
        const int n = s.Hits(ray, 0, 1e30, hits, Shape::kMaxHits);
        INFO("ray " << i);
        REQUIRE(n % 2 == 0);
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 p = ray.At(hits[k].t);
            const glm::dvec3 nrm = glm::normalize(hits[k].n);
            CHECK(s.Inside(p - 1e-6 * size * nrm));
            CHECK_FALSE(s.Inside(p + 1e-6 * size * nrm));
            ++crossings;
        }
    }
    CHECK(crossings > 200);
}

}  // namespace

TEST_CASE("Ovus: POV-Ray's spindle touches both spheres", "[shapes][ovus]") {
    for (const glm::dvec2 bt : {glm::dvec2(1, 0.6), glm::dvec2(0.5, 0.9), glm::dvec2(1, 1)}) {
        const OvusShape o(bt.x, bt.y);
        const Spindle& s = o.Join();
        INFO("bottom " << bt.x << " top " << bt.y);
        // The ends of the band lie on the spheres and on the spindle's circle.
        for (const double y : {s.y0, s.y1}) {
            const glm::dvec3 centre = y == s.y0 ? glm::dvec3(0) : glm::dvec3(0, bt.x, 0);
            const double radius = y == s.y0 ? bt.x : bt.y;
            const double h =
                std::sqrt(std::max(0.0, radius * radius - (y - centre.y) * (y - centre.y)));
            CHECK(std::hypot(h + s.a, y - s.c) == Approx(s.r).epsilon(1e-12));
            // Tangent there: the sphere's normal is the spindle's.
            const glm::dvec3 p(h, y, 0);
            CHECK(glm::dot(s.Normal(p), glm::normalize(p - centre)) == Approx(1).epsilon(1e-9));
        }
        CHECK(s.y0 < s.y1);
    }
}

TEST_CASE("Ovus: crossings, normals and inside", "[shapes][ovus]") {
    CheckCrossings(OvusShape(1, 0.6), 3);
    CheckCrossings(OvusShape(0.5, 0.9), 4);
    // Along the axis: the bottom of the bottom sphere and the top of the top one.
    const OvusShape o(1, 0.6);
    LocalHit hits[Shape::kMaxHits];
    const Ray up{glm::dvec3(0, -5, 0), glm::dvec3(0, 1, 0)};
    const int n = o.Hits(up, 0, 1e30, hits, Shape::kMaxHits);
    REQUIRE(n == 2);
    const double lo = std::min(hits[0].t, hits[1].t), hi = std::max(hits[0].t, hits[1].t);
    CHECK(lo == Approx(4));
    CHECK(hi == Approx(5 + 1.6));
    CHECK(o.Inside(glm::dvec3(0, 0.8, 0)));
    CHECK_FALSE(o.Inside(glm::dvec3(0, 1.7, 0)));
    CHECK_FALSE(o.Inside(glm::dvec3(1.01, 0, 0)));
    // Across the spindle's band, at its middle: the width the spindle gives.
    const Spindle& s = o.Join();
    const double y = 0.5 * (s.y0 + s.y1);
    const double w = std::sqrt(s.r * s.r - (y - s.c) * (y - s.c)) - s.a;
    const Ray across{glm::dvec3(-5, y, 0), glm::dvec3(1, 0, 0)};
    REQUIRE(o.Hits(across, 0, 1e30, hits, Shape::kMaxHits) == 2);
    CHECK(std::fabs(-5 + hits[0].t) == Approx(w).epsilon(1e-10));
    CHECK(glm::normalize(hits[0].n).y == Approx(glm::normalize(s.Normal({-w, y, 0})).y));
}

TEST_CASE("Lemon: the spindle passes through both rims", "[shapes][lemon]") {
    scene::Lemon l;
    l.base = {0, 0, 0};
    l.apex = {0, 2, 0};
    l.baseRadius = 0.6;
    l.apexRadius = 0.2;
    l.innerRadius = 1.5;
    const LemonShape s(l);
    const Spindle& b = s.Body();
    CHECK(std::hypot(0.3 + b.a, 0 - b.c) == Approx(b.r).epsilon(1e-12));
    CHECK(std::hypot(0.1 + b.a, 1 - b.c) == Approx(b.r).epsilon(1e-12));
    CHECK(b.r == Approx(0.75));
    CheckCrossings(s, 5);
    // Along the axis: the two caps, out along it.
    LocalHit hits[Shape::kMaxHits];
    const Ray up{glm::dvec3(0, -1, 0), glm::dvec3(0, 1, 0)};
    REQUIRE(s.Hits(up, 0, 1e30, hits, Shape::kMaxHits) == 2);
    for (int k = 0; k < 2; ++k) {
        const bool top = hits[k].t > 2;
        CHECK(hits[k].t == Approx(top ? 3 : 1));
        CHECK(glm::normalize(hits[k].n).y == Approx(top ? 1 : -1));
    }
    // Open: the axis passes through without a crossing.
    l.open = true;
    CHECK(LemonShape(l).Hits(up, 0, 1e30, hits, Shape::kMaxHits) == 0);
}

TEST_CASE("Lemon: any axis, a pointed lemon, a too small inner radius", "[shapes][lemon]") {
    scene::Lemon l;
    l.base = {1, -1, 0.5};
    l.apex = {-0.5, 1, 2};
    l.baseRadius = 0;
    l.apexRadius = 0;
    l.innerRadius = 2;
    const LemonShape pointed(l);
    CheckCrossings(pointed, 6);
    CHECK(pointed.Inside(0.5 * (l.base + l.apex)));
    CHECK_FALSE(pointed.Inside(l.base - 0.01 * (l.apex - l.base)));
    // Raised to the smallest radius through both rims: for radii 0 that is half the axis, a
    // sphere.
    l.innerRadius = 0.1;
    const LemonShape sphere(l);
    const double half = 0.5 * glm::length(l.apex - l.base);
    CHECK(sphere.Body().r * glm::length(l.apex - l.base) == Approx(half));
    CHECK(sphere.Body().a == Approx(0).margin(1e-12));
    CheckCrossings(sphere, 7);
}
