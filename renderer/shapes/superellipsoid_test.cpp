// superellipsoid: crossings on the surface (value 0 to rounding) with the gradient as normal,
// inside and outside, rays along the axes and edges, grazing rays, the exponent extremes.
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/math/rng.h"
#include "renderer/shapes/shape_test_support.h"
#include "renderer/shapes/superellipsoid.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

using testing::RandomUnit;

// A point of the surface in direction u: the value is homogeneous of degree one, so the
// point is u / (value(u) + 1).
glm::dvec3 SurfacePoint(const SuperellipsoidShape& s, glm::dvec3 u) {
    return u / (s.Value(u) + 1);
}

}  // namespace

TEST_CASE("Superellipsoid: the value is POV-Ray's", "[shapes][superellipsoid]") {
    const SuperellipsoidShape sphere(1, 1);
    CHECK(sphere.Value({0.6, 0.8, 0}) == Approx(0).margin(1e-15));
    CHECK(sphere.Value({0, 0, 0.5}) == Approx(-0.5));
    const SuperellipsoidShape cube(0.01, 0.01);  // near a cube: the max norm
    CHECK(cube.Value({0.9, 0.9, 0.9}) < 0);
    CHECK(cube.Value({1.02, 0.1, 0.1}) > 0);
    // e = 2, n = 2: |x| + |y| + |z| = 1 (the octahedron).
    const SuperellipsoidShape oct(2, 2);
    CHECK(oct.Value({0.2, 0.3, 0.5}) == Approx(0).margin(1e-15));
    CHECK(oct.Inside({0.2, 0.3, 0.49}));
    CHECK_FALSE(oct.Inside({0.2, 0.3, 0.51}));
}

TEST_CASE("Superellipsoid: rays at sampled surface points hit them", "[shapes][superellipsoid]") {
    for (const glm::dvec2 en : {glm::dvec2(1, 1), glm::dvec2(0.2, 0.3), glm::dvec2(1, 0.2),
                                glm::dvec2(2, 2), glm::dvec2(2.5, 3), glm::dvec2(0.05, 1.5)}) {
        const SuperellipsoidShape s(en.x, en.y);
        math::Rng rng(7);
        int found = 0, tried = 0;
        for (int i = 0; i < 400; ++i) {
            const glm::dvec3 p = SurfacePoint(s, RandomUnit(rng));
            const glm::dvec3 n = glm::normalize(s.Gradient(p));
            glm::dvec3 d = RandomUnit(rng);
            if (glm::dot(d, n) > 0) d = -d;
            if (glm::dot(d, n) > -0.1) continue;
            ++tried;
            const double dist = 3 + rng.Uniform();
            const Ray ray{p - dist * d, d * 2.0};
            LocalHit hits[Shape::kMaxHits];
            const int nh = s.Hits(ray, 0, 1e30, hits, Shape::kMaxHits);
            INFO("e " << en.x << " n " << en.y << " sample " << i);
            bool at = false;
            for (int k = 0; k < nh; ++k) {
                const glm::dvec3 q = ray.At(hits[k].t);
                REQUIRE(std::fabs(s.Value(q)) < 1e-9);
                if (glm::length(q - p) < 1e-7) {
                    at = true;
                    CHECK(glm::dot(glm::normalize(hits[k].n), n) == Approx(1).margin(1e-9));
                }
            }
            // The crossings come in pairs on a closed surface (a ray from outside to outside).
            CHECK(nh % 2 == 0);
            found += at;
        }
        CHECK(found == tried);
    }
}

TEST_CASE("Superellipsoid: rays along the axes, edges and grazing", "[shapes][superellipsoid]") {
    const SuperellipsoidShape box(0.2, 0.2);
    LocalHit hits[Shape::kMaxHits];
    // Down the y axis: the flat faces at +-1 (to the box's rounding).
    int n = box.Hits(Ray{{0, 5, 0}, {0, -1, 0}}, 0, 1e30, hits, Shape::kMaxHits);
    REQUIRE(n == 2);
    CHECK(std::min(hits[0].t, hits[1].t) == Approx(4).epsilon(1e-9));
    CHECK(std::max(hits[0].t, hits[1].t) == Approx(6).epsilon(1e-9));
    // Along a diagonal through the rounded corner.
    const glm::dvec3 d = glm::normalize(glm::dvec3(-1, -1, -1));
    n = box.Hits(Ray{{3, 3, 3}, d}, 0, 1e30, hits, Shape::kMaxHits);
    REQUIRE(n == 2);
    for (int k = 0; k < n; ++k) CHECK(std::fabs(box.Value(glm::dvec3(3) + hits[k].t * d)) < 1e-9);
    // A ray in the plane z = 0.999 of a near-cube just under its top crosses it twice; one
    // above does not.
    const SuperellipsoidShape sphere(1, 1);
    n = sphere.Hits(Ray{{-3, 0, 1 - 1e-6}, {1, 0, 0}}, 0, 1e30, hits, Shape::kMaxHits);
    CHECK(n == 2);
    n = sphere.Hits(Ray{{-3, 0, 1 + 1e-6}, {1, 0, 0}}, 0, 1e30, hits, Shape::kMaxHits);
    CHECK(n == 0);
    // tMax before the surface, and the start tolerance.
    CHECK(sphere.Hits(Ray{{-3, 0, 0}, {1, 0, 0}}, 0, 1.9, hits, Shape::kMaxHits) == 0);
    CHECK(sphere.Hits(Ray{{-1, 0, 0}, {1, 0, 0}}, 0, 1e30, hits, Shape::kMaxHits) == 1);
}
