#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/shapes/julia_fractal.h"

using namespace nsc;
using namespace nsc::shapes;

namespace {

using Julia = scene::JuliaFractal;

// The first crossing of the ray from `o` along the unit `d`, or -1.
double FirstCrossing(const JuliaFractalShape& s, glm::dvec3 o, glm::dvec3 d,
                     glm::dvec3* normal = nullptr) {
    LocalHit hit;
    if (!s.Nearest(Ray{o, d}, 0, 100, &hit)) return -1;
    if (normal) *normal = glm::normalize(hit.n);
    return hit.t;
}

}  // namespace

TEST_CASE("julia_fractal: the quaternion z^2 set of c = 0 is the unit ball", "[julia]") {
    Julia j;
    j.c = glm::dvec4(0);
    j.maxIteration = 20;
    j.precision = 100;
    JuliaFractalShape s(j);
    CHECK(s.Inside({0.5, 0.3, -0.2}));
    CHECK(!s.Inside({0.8, 0.6, 0.1}));
    for (glm::dvec3 d : {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, 2, 3)),
                         glm::normalize(glm::dvec3(-1, 0.5, 0.2))}) {
        glm::dvec3 n(0.0);
        const double t = FirstCrossing(s, -4.0 * d, d, &n);
        CHECK(t == Approx(3).margin(1e-5));
        CHECK(glm::dot(n, -d) == Approx(1).margin(1e-4));  // radial, out of the set
    }
    // A ray past the ball misses. From inside, the way out is not found: the set reaches the
    // bounding sphere here, and POV-Ray's march ends at the sphere before its last step.
    CHECK(FirstCrossing(s, {1.2, 0, -4}, {0, 0, 1}) < 0);
    CHECK(FirstCrossing(s, {0, 0, 0}, {0, 0, 1}) < 0);
}

TEST_CASE("julia_fractal: the hypercomplex z^2 set of c = 0 in its duplex form", "[julia]") {
    // With w = 0: |(x, y + z)| <= 1 and |(x, y - z)| <= 1.
    Julia j;
    j.algebra = Julia::Algebra::Hypercomplex;
    j.c = glm::dvec4(0);
    j.maxIteration = 20;
    j.precision = 100;
    JuliaFractalShape s(j);
    CHECK(FirstCrossing(s, {-4, 0, 0}, {1, 0, 0}) == Approx(3).margin(1e-5));
    CHECK(FirstCrossing(s, {0, 0, -4}, {0, 0, 1}) == Approx(3).margin(1e-5));
    CHECK(FirstCrossing(s, {0, 0, 0}, {1, 0, 0}) == Approx(1).margin(1e-5));  // from inside
    // Along y = z the first component reaches 1 at y = z = 0.5.
    const glm::dvec3 d = glm::normalize(glm::dvec3(0, 1, 1));
    CHECK(FirstCrossing(s, -4.0 * d, d) == Approx(4 - 0.5 * std::sqrt(2.0)).margin(1e-5));
    // The slice w = 0.5 (slice <0, 0, 0, 1>, 0.5): |(x - 0.5, y)| <= 1 and |(x + 0.5, y)| <= 1.
    j.distance = 0.5;
    JuliaFractalShape sliced(j);
    CHECK(FirstCrossing(sliced, {-4, 0, 0}, {1, 0, 0}) == Approx(3.5).margin(1e-5));
}

TEST_CASE("julia_fractal: every function iterates to a finite, deterministic shape", "[julia]") {
    for (int f = 0; f <= static_cast<int>(Julia::Function::Pwr); ++f) {
        Julia j;
        j.algebra = Julia::Algebra::Hypercomplex;
        j.function = static_cast<Julia::Function>(f);
        j.exponent = glm::dvec2(2, 0.3);
        j.c = glm::dvec4(0.2, 0.1, 0.3, -0.1);
        j.maxIteration = 6;
        JuliaFractalShape s(j);
        for (int k = 0; k < 20; ++k) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(std::sin(k), std::cos(3 * k), 1.0));
            LocalHit a[8], b[8];
            const int n = s.Hits(Ray{-6.0 * d, d}, 0, 100, a, 8);
            REQUIRE(n == s.Hits(Ray{-6.0 * d, d}, 0, 100, b, 8));
            for (int i = 0; i < n; ++i) {
                CHECK(std::isfinite(a[i].t));
                CHECK(a[i].t == b[i].t);
                CHECK(a[i].t > 1.9);  // within the bounding sphere of radius 4
                if (i > 0) CHECK(a[i].t > a[i - 1].t);
            }
        }
    }
}
