#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/math/ray.h"
#include "renderer/math/rng.h"
#include "renderer/math/roots.h"
#include "renderer/math/transform.h"

using namespace nsc::math;

TEST_CASE("Rng is deterministic per seed and uniform in [0,1)", "[math]") {
    Rng a(42), b(42), c(43);
    bool differs = false;
    double sum = 0;
    for (int i = 0; i < 10000; ++i) {
        double x = a.Uniform();
        REQUIRE(x == b.Uniform());
        if (x != c.Uniform()) differs = true;
        REQUIRE(x >= 0.0);
        REQUIRE(x < 1.0);
        sum += x;
    }
    REQUIRE(differs);
    REQUIRE(sum / 10000 == Approx(0.5).margin(0.02));
    REQUIRE(Rng::Hash(1, 2) != Rng::Hash(2, 1));
}

TEST_CASE("Quadratic roots are accurate without cancellation", "[math]") {
    double t0, t1;
    REQUIRE(SolveQuadratic(1, -3, 2, &t0, &t1) == 2);
    REQUIRE(t0 == Approx(1));
    REQUIRE(t1 == Approx(2));
    // Roots 1e-8 and 1e8: the naive formula loses the small one entirely.
    REQUIRE(SolveQuadratic(1, -(1e8 + 1e-8), 1, &t0, &t1) == 2);
    REQUIRE(t0 == Approx(1e-8).epsilon(1e-12));
    REQUIRE(t1 == Approx(1e8).epsilon(1e-12));
    REQUIRE(SolveQuadratic(1, 0, 1, &t0, &t1) == 0);
}

TEST_CASE("Polynomial roots of random quartics with known roots", "[math]") {
    for (int seed = 0; seed < 1000; ++seed) {
        Rng rng(seed);
        std::vector<double> r(4);
        for (auto& x : r) x = rng.Uniform() * 20 - 10;
        std::sort(r.begin(), r.end());
        if (r[1] - r[0] < 1e-3 || r[2] - r[1] < 1e-3 || r[3] - r[2] < 1e-3) continue;
        // (t-r0)(t-r1)(t-r2)(t-r3) expanded
        double c[5] = {1, 0, 0, 0, 0};
        double poly[5] = {1, 0, 0, 0, 0};
        int deg = 0;
        for (double root : r) {
            double next[5] = {0, 0, 0, 0, 0};
            for (int i = 0; i <= deg; ++i) {
                next[i + 1] += poly[i];
                next[i] -= root * poly[i];
            }
            ++deg;
            std::copy(next, next + 5, poly);
        }
        std::copy(poly, poly + 5, c);
        double found[4];
        int n = SolvePolynomial(c, -20, 20, found);
        REQUIRE(n == 4);
        for (int i = 0; i < 4; ++i) REQUIRE(found[i] == Approx(r[i]).margin(1e-9));
        // A sub-interval holds only the roots inside it.
        double mid = 0.5 * (r[1] + r[2]);
        n = SolvePolynomial(c, mid, 20, found);
        REQUIRE(n == 2);
        REQUIRE(found[0] == Approx(r[2]).margin(1e-9));
    }
}

TEST_CASE("SolvePolynomial isolates the six roots of a sextic (the cubic lathe's degree)",
          "[math]") {
    // Roots in [0, 1], two of them 1e-6 apart, with a scale factor: (t - r0) ... (t - r5) * 3.
    const double r[6] = {0.05, 0.2, 0.4, 0.400001, 0.75, 0.99};
    double poly[7] = {3, 0, 0, 0, 0, 0, 0};
    for (int deg = 0; deg < 6; ++deg) {
        double next[7] = {0, 0, 0, 0, 0, 0, 0};
        for (int i = 0; i <= deg; ++i) {
            next[i + 1] += poly[i];
            next[i] -= r[deg] * poly[i];
        }
        std::copy(next, next + 7, poly);
    }
    double found[8];
    REQUIRE(SolvePolynomial(poly, 0, 1, found) == 6);
    for (int i = 0; i < 6; ++i) REQUIRE(found[i] == Approx(r[i]).margin(1e-9));
    REQUIRE(SolvePolynomial(poly, 0.3, 0.8, found) == 3);
    // Beyond the supported degree: no roots rather than a wrong answer.
    const double nine[10] = {-1, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    REQUIRE(SolvePolynomial(nine, 0, 2, found) == 0);
}

TEST_CASE("Transform moves points, vectors and normals consistently", "[math]") {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                   glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(0.3, 1, 0.2)) *
                   glm::scale(glm::dmat4(1.0), glm::dvec3(2, 0.5, 3));
    Transform xf(m);
    REQUIRE(xf.Valid());
    Rng rng(7);
    for (int i = 0; i < 100; ++i) {
        glm::dvec3 p(rng.Uniform(), rng.Uniform(), rng.Uniform());
        glm::dvec3 back = xf.Inverted().Point(xf.Point(p));
        REQUIRE(glm::length(back - p) < 1e-12);
        // A normal stays perpendicular to transformed tangents.
        glm::dvec3 n = glm::normalize(glm::dvec3(rng.Uniform() - 0.5, rng.Uniform() - 0.5, 1));
        glm::dvec3 t = glm::cross(n, glm::dvec3(1, 0, 0));
        REQUIRE(std::abs(glm::dot(xf.Normal(n), xf.Vector(t))) < 1e-12);
    }
    REQUIRE_FALSE(Transform(glm::dmat4(0.0)).Valid());
}

TEST_CASE("Bounds slab test", "[math]") {
    Bounds3 b(glm::dvec3(-1), glm::dvec3(1));
    auto hit = [&](glm::dvec3 o, glm::dvec3 d) { return b.IntersectP(o, 1.0 / d, 0.0, kInfinity); };
    REQUIRE(hit({0, 0, -5}, {0, 0, 1}));
    REQUIRE_FALSE(hit({0, 0, -5}, {0, 0, -1}));
    REQUIRE_FALSE(hit({2, 0, -5}, {0, 0, 1}));
    REQUIRE(hit({1, 0, -5}, {0, 0, 1}));  // on a face: kept
    Bounds3 flat(glm::dvec3(-1, 0, -1), glm::dvec3(1, 0, 1));
    REQUIRE(flat.IntersectP({0, 1, 0}, 1.0 / glm::dvec3(0.1, -1, 0.1), 0.0, kInfinity));
    REQUIRE(Transform(glm::scale(glm::dmat4(1.0), glm::dvec3(2)))(b).max.x == Approx(2));
}
