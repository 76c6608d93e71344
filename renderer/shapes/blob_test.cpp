#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/math/rng.h"
#include "renderer/shapes/blob.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

using Component = scene::Blob::Component;

Component Sphere(glm::dvec3 c, double r, double s) {
    Component k;
    k.center = c;
    k.radius = r;
    k.strength = s;
    return k;
}

Component Cylinder(glm::dvec3 a, glm::dvec3 b, double r, double s) {
    Component k;
    k.kind = Component::Kind::Cylinder;
    k.center = a;
    k.apex = b;
    k.radius = r;
    k.strength = s;
    return k;
}

glm::dvec3 RandomUnit(math::Rng& rng) {
    for (;;) {
        glm::dvec3 v(2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1, 2 * rng.Uniform() - 1);
        const double l = glm::length(v);
        if (l > 0.1 && l <= 1) return v / l;
    }
}

}  // namespace

TEST_CASE("blob: a lone sphere component is the sphere where its density meets the threshold",
          "[blob]") {
    // s (1 - d^2/r^2)^2 = T at d = r sqrt(1 - sqrt(T / s)).
    scene::Blob b;
    b.threshold = 0.25;
    b.components = {Sphere({1, 2, 3}, 2, 1)};
    BlobShape shape(b);
    const double d = 2 * std::sqrt(1 - std::sqrt(0.25));
    math::Rng rng(7);
    for (int i = 0; i < 500; ++i) {
        const glm::dvec3 dir = RandomUnit(rng);
        const glm::dvec3 o = glm::dvec3(1, 2, 3) - 6.0 * dir;
        LocalHit hits[8];
        const int n = shape.Hits(Ray{o, dir}, 0, 100, hits, 8);
        REQUIRE(n == 2);
        const double near = std::min(hits[0].t, hits[1].t), far = std::max(hits[0].t, hits[1].t);
        CHECK(near == Approx(6 - d).margin(1e-9));
        CHECK(far == Approx(6 + d).margin(1e-9));
        const glm::dvec3 p = o + near * dir;
        const glm::dvec3 n0 = glm::normalize(hits[0].t < hits[1].t ? hits[0].n : hits[1].n);
        CHECK(glm::dot(n0, glm::normalize(p - glm::dvec3(1, 2, 3))) == Approx(1).margin(1e-9));
        CHECK(shape.Density(p) == Approx(0.25).margin(1e-9));
    }
    CHECK(shape.Inside({1, 2, 3}));
    CHECK(!shape.Inside({1, 2, 3 + d + 1e-3}));
}

TEST_CASE("blob: crossings lie on the threshold, in order, for mixed components", "[blob]") {
    scene::Blob b;
    b.threshold = 0.6;
    b.components = {Sphere({0.75, 0, 0}, 1, 1), Sphere({-0.375, 0.65, 0}, 1, 1),
                    Sphere({-0.375, -0.65, 0}, 1, 1), Sphere({0, 0, -0.5}, 0.6, -2),
                    Cylinder({-1, -1, 0}, {1, 1, 0.5}, 0.5, 1.2)};
    b.components[1].blobFromComponent =
        glm::scale(glm::dmat4(1.0), glm::dvec3(1.3, 0.8, 1.0));  // an ellipsoid
    BlobShape shape(b);
    math::Rng rng(11);
    int crossings = 0;
    for (int i = 0; i < 2000; ++i) {
        const glm::dvec3 dir = RandomUnit(rng);
        const glm::dvec3 target(rng.Uniform() - 0.5, rng.Uniform() - 0.5, rng.Uniform() - 0.5);
        const glm::dvec3 o = target - 5.0 * dir;
        LocalHit hits[8];
        const int n = shape.Hits(Ray{o, dir}, 0, 100, hits, 8);
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 p = o + hits[k].t * dir;
            CHECK(shape.Density(p) == Approx(0.6).margin(1e-7));
            if (k > 0) CHECK(hits[k].t > hits[k - 1].t);
            // The normal points out: just outside along it the density is below the threshold.
            const glm::dvec3 nn = glm::normalize(hits[k].n);
            CHECK(shape.Density(p + 1e-5 * nn) < shape.Density(p - 1e-5 * nn));
        }
        crossings += n;
        // Inside-ness alternates between crossings.
        if (n >= 2) CHECK(shape.Inside(o + 0.5 * (hits[0].t + hits[1].t) * dir));
        LocalHit nearest;
        if (shape.Nearest(Ray{o, dir}, 0, 100, &nearest)) {
            REQUIRE(n > 0);
            CHECK(nearest.t == hits[0].t);
        } else {
            CHECK(n == 0);
        }
    }
    CHECK(crossings > 1000);
}

TEST_CASE("blob: a cylinder component is round about its axis, with round ends", "[blob]") {
    scene::Blob b;
    b.threshold = 0.5;
    b.components = {Cylinder({0, 0, 0}, {0, 4, 0}, 1, 1)};
    BlobShape shape(b);
    const double d = std::sqrt(1 - std::sqrt(0.5));
    LocalHit hit;
    // Across the body (from -z), and down onto the top end (a hemisphere about the apex).
    REQUIRE(shape.Nearest(Ray{{0, 2, -5}, {0, 0, 1}}, 0, 100, &hit));
    CHECK(hit.t == Approx(5 - d).margin(1e-9));
    REQUIRE(shape.Nearest(Ray{{0, 9, 0}, {0, -1, 0}}, 0, 100, &hit));
    CHECK(hit.t == Approx(5 - d).margin(1e-9));
    REQUIRE(shape.Nearest(Ray{{0.3, 9, 0}, {0, -1, 0}}, 0, 100, &hit));
    CHECK(hit.t == Approx(5 - std::sqrt(d * d - 0.09)).margin(1e-9));
    // Grazing the body 1e-6 outside its surface: no crossing; 1e-6 inside: two.
    LocalHit hits[8];
    CHECK(shape.Hits(Ray{{d + 1e-6, 2, -5}, {0, 0, 1}}, 0, 100, hits, 8) == 0);
    CHECK(shape.Hits(Ray{{d - 1e-6, 2, -5}, {0, 0, 1}}, 0, 100, hits, 8) == 2);
}

TEST_CASE("blob: POV-Ray's start tolerance and the threshold edge cases", "[blob]") {
    scene::Blob b;
    b.threshold = 0.5;
    b.components = {Sphere({0, 0, 0}, 1, 1)};
    BlobShape shape(b);
    const double d = std::sqrt(1 - std::sqrt(0.5));
    LocalHit hits[8];
    // A ray starting on the surface does not find it again (POV-Ray's 1e-2).
    CHECK(shape.Hits(Ray{{0, 0, -d}, {0, 0, -1}}, 0, 100, hits, 8) == 0);
    CHECK(shape.Hits(Ray{{0, 0, -d}, {0, 0, 1}}, 0, 100, hits, 8) == 1);
    // A scaled direction: t stays the ray's own parameter.
    REQUIRE(shape.Hits(Ray{{0, 0, -5}, {0, 0, 2}}, 0, 100, hits, 8) == 2);
    CHECK(std::min(hits[0].t, hits[1].t) == Approx((5 - d) / 2).margin(1e-9));
    // A strength below the threshold leaves nothing; a negative component alone neither.
    b.components = {Sphere({0, 0, 0}, 1, 0.4)};
    CHECK(BlobShape(b).Hits(Ray{{0, 0, -5}, {0, 0, 1}}, 0, 100, hits, 8) == 0);
    b.components = {Sphere({0, 0, 0}, 1, -1)};
    BlobShape negative(b);
    CHECK(negative.Hits(Ray{{0, 0, -5}, {0, 0, 1}}, 0, 100, hits, 8) == 0);
    CHECK(negative.ObjectBounds().Empty());
}
