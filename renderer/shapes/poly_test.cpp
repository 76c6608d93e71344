#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "renderer/math/rng.h"
#include "renderer/shapes/poly.h"
#include "renderer/shapes/shape_test_support.h"
#include "renderer/shapes/torus.h"

using namespace nsc;
using namespace nsc::shapes;
using math::Rng;

namespace {

using testing::RandomUnit;

using Powers = std::tuple<int, int, int>;

// A poly from its terms {x power, y power, z power} -> coefficient, in POV-Ray's term order.
scene::Poly MakePoly(int order, const std::map<Powers, double>& terms, bool sturm = false) {
    scene::Poly p;
    p.order = order;
    p.sturm = sturm;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) {
                auto it = terms.find({i, j, k});
                p.coefficients.push_back(it == terms.end() ? 0.0 : it->second);
            }
    return p;
}

// POV-Ray's torus (about the y axis) as a quartic.
scene::Poly TorusQuartic(double R, double r, bool sturm = false) {
    const double K = R * R - r * r;
    return MakePoly(4,
                    {{{4, 0, 0}, 1},
                     {{0, 4, 0}, 1},
                     {{0, 0, 4}, 1},
                     {{2, 2, 0}, 2},
                     {{2, 0, 2}, 2},
                     {{0, 2, 2}, 2},
                     {{2, 0, 0}, 2 * K - 4 * R * R},
                     {{0, 2, 0}, 2 * K},
                     {{0, 0, 2}, 2 * K - 4 * R * R},
                     {{0, 0, 0}, K * K}},
                    sturm);
}

std::vector<double> SortedTs(const Shape& s, const math::Ray& ray, double tMin = 0) {
    LocalHit hits[Shape::kMaxHits];
    const int n = s.Hits(ray, tMin, math::kInfinity, hits, Shape::kMaxHits);
    std::vector<double> ts;
    for (int i = 0; i < n; ++i) ts.push_back(hits[i].t);
    std::sort(ts.begin(), ts.end());
    return ts;
}

}  // namespace

TEST_CASE("Poly: the term order is POV-Ray's", "[shapes]") {
    // quartic's a00 is x^4, a03 x^3, a04 x^2 y^2, a20 y^4, a30 z^4, a34 the constant.
    scene::Poly p;
    p.order = 4;
    p.coefficients.assign(35, 0.0);
    p.coefficients[0] = 1;    // x^4
    p.coefficients[3] = 2;    // x^3
    p.coefficients[4] = 3;    // x^2 y^2
    p.coefficients[20] = 5;   // y^4
    p.coefficients[30] = 7;   // z^4
    p.coefficients[34] = 11;  // 1
    const PolyShape s(p);
    const double x = 1.5, y = -0.5, z = 2;
    REQUIRE(s.Value({x, y, z}) == Approx(std::pow(x, 4) + 2 * x * x * x + 3 * x * x * y * y +
                                         5 * std::pow(y, 4) + 7 * std::pow(z, 4) + 11));
    REQUIRE(MakePoly(4, {{{3, 0, 1}, 1}}).coefficients[2] == 1);  // a02 is x^3 z
    REQUIRE(MakePoly(3, {{{0, 0, 0}, 1}}).coefficients.size() == 20);
    REQUIRE(MakePoly(7, {}).coefficients.size() == 120);
}

TEST_CASE("Poly: a torus quartic is hit where the torus is, with its normals", "[shapes]") {
    const double R = 2, r = 0.5;
    const TorusShape torus(R, r);
    for (bool sturm : {false, true}) {
        const PolyShape poly(TorusQuartic(R, r, sturm));
        int compared = 0, grazing = 0;
        for (int seed = 0; seed < 3000; ++seed) {
            Rng rng(seed);
            const glm::dvec3 origin = RandomUnit(rng) * (4 + 20 * rng.Uniform());
            // Aim at a point of the torus's box, some rays just above the tube (grazing).
            glm::dvec3 target(rng.Uniform() * 5 - 2.5, rng.Uniform() * 1.2 - 0.6,
                              rng.Uniform() * 5 - 2.5);
            const math::Ray ray{origin, (target - origin) * (0.5 + rng.Uniform())};
            LocalHit th[8], ph[8];
            const int nt = torus.Hits(ray, 0, math::kInfinity, th, 8);
            const int np = poly.Hits(ray, 0, math::kInfinity, ph, 8);
            std::vector<double> tt, pt;
            for (int i = 0; i < nt; ++i) tt.push_back(th[i].t);
            for (int i = 0; i < np; ++i) pt.push_back(ph[i].t);
            std::sort(tt.begin(), tt.end());
            std::sort(pt.begin(), pt.end());
            INFO("seed " << seed << " sturm " << sturm);
            // A pair of crossings closer than the tolerance may merge into a tangency.
            const double scale = glm::length(ray.direction);
            bool close = false;
            for (std::size_t i = 1; i < tt.size(); ++i) close |= (tt[i] - tt[i - 1]) * scale < 1e-3;
            if (close) {
                ++grazing;
                continue;
            }
            REQUIRE(pt.size() == tt.size());
            for (std::size_t i = 0; i < tt.size(); ++i)
                REQUIRE(pt[i] == Approx(tt[i]).epsilon(1e-9));
            for (int i = 0; i < np; ++i) {
                const glm::dvec3 p = ray.origin + ph[i].t * ray.direction;
                REQUIRE(std::abs(poly.Value(p)) < 1e-9 * (1 + glm::dot(p, p) * glm::dot(p, p)));
                // The outward normal: the torus's.
                const double rho = std::sqrt(p.x * p.x + p.z * p.z);
                const glm::dvec3 n = glm::normalize(p - glm::dvec3(p.x, 0, p.z) * (R / rho));
                REQUIRE(glm::dot(glm::normalize(ph[i].n), n) == Approx(1).margin(1e-6));
            }
            ++compared;
        }
        REQUIRE(compared > 2500);
        // Inside: the tube, not the hole.
        REQUIRE(poly.Inside({2, 0, 0}));
        REQUIRE(poly.Inside({0, 0.2, -2.3}));
        REQUIRE_FALSE(poly.Inside({0, 0, 0}));
        REQUIRE_FALSE(poly.Inside({3, 0, 0}));
    }
}

TEST_CASE("Poly: rays grazing a torus quartic's top find a crossing pair or none", "[shapes]") {
    const double R = 2, r = 0.5;
    for (bool sturm : {false, true}) {
        const PolyShape poly(TorusQuartic(R, r, sturm));
        // Along x at height y = r - e: the tube's top is crossed twice near x = +-2.
        for (double e : {1e-2, 1e-4, 1e-6, 1e-8}) {
            const std::vector<double> ts = SortedTs(poly, math::Ray{{-10, r - e, 0}, {1, 0, 0}});
            INFO("e " << e);
            REQUIRE(ts.size() == 4);
            const double half = std::sqrt(r * r - (r - e) * (r - e));
            REQUIRE(ts[0] == Approx(10 - 2 - half).margin(1e-7));
            REQUIRE(ts[1] == Approx(10 - 2 + half).margin(1e-7));
        }
        // Just above: no crossing.
        for (double e : {1e-8, 1e-5, 1e-2})
            REQUIRE(SortedTs(poly, math::Ray{{-10, r + e, 0}, {1, 0, 0}}).empty());
    }
}

TEST_CASE("Poly: order 2 is a sphere, order 6 a sphere too, order 3 and 7", "[shapes]") {
    const PolyShape sphere2(
        MakePoly(2, {{{2, 0, 0}, 1}, {{0, 2, 0}, 1}, {{0, 0, 2}, 1}, {{0, 0, 0}, -4}}));
    std::vector<double> ts = SortedTs(sphere2, math::Ray{{0, 0, -10}, {0, 0, 2}});
    REQUIRE(ts.size() == 2);
    REQUIRE(ts[0] == Approx(4));
    REQUIRE(ts[1] == Approx(6));
    // (x^2 + y^2 + z^2)^3 = 8: the sphere of radius sqrt 2 as a sextic.
    std::map<Powers, double> sextic;
    for (int i = 0; i <= 3; ++i)
        for (int j = 0; i + j <= 3; ++j) {
            const int k = 3 - i - j;
            const double multinomial =
                6.0 / (std::tgamma(i + 1) * std::tgamma(j + 1) * std::tgamma(k + 1));
            sextic[{2 * i, 2 * j, 2 * k}] = multinomial;
        }
    sextic[{0, 0, 0}] = -8;
    const PolyShape sphere6(MakePoly(6, sextic));
    Rng rng(7);
    for (int n = 0; n < 200; ++n) {
        const glm::dvec3 d = RandomUnit(rng);
        const glm::dvec3 o = -5.0 * d + 0.5 * RandomUnit(rng);
        ts = SortedTs(sphere6, math::Ray{o, d});
        REQUIRE(ts.size() == 2);
        for (double t : ts) REQUIRE(glm::length(o + t * d) == Approx(std::sqrt(2.0)));
    }
    REQUIRE(sphere6.Inside({0.5, 0.5, 0.5}));
    REQUIRE_FALSE(sphere6.Inside({1.5, 0.5, 0}));
    // x^3 - x = y... as a cubic surface: x^3 - x - y = 0, crossed by the ray along x at y = 0
    // at x = -1, 0, 1.
    const PolyShape cubic(MakePoly(3, {{{3, 0, 0}, 1}, {{1, 0, 0}, -1}, {{0, 1, 0}, -1}}));
    ts = SortedTs(cubic, math::Ray{{-5, 0, 0.3}, {1, 0, 0}});
    REQUIRE(ts.size() == 3);
    REQUIRE(ts[0] == Approx(4));
    REQUIRE(ts[1] == Approx(5));
    REQUIRE(ts[2] == Approx(6));
    // x^7 - z = 0: along x at z = 1 a single crossing at x = 1.
    const PolyShape septic(MakePoly(7, {{{7, 0, 0}, 1}, {{0, 0, 1}, -1}}));
    ts = SortedTs(septic, math::Ray{{-3, 0.5, 1}, {1, 0, 0}});
    REQUIRE(ts.size() == 1);
    REQUIRE(ts[0] == Approx(4));
}

TEST_CASE("Poly: the start tolerance, a singular point, tMax", "[shapes]") {
    const PolyShape torus(TorusQuartic(2, 0.5));
    // From a point on the surface (x = 2.5), the crossing it starts on is not found.
    std::vector<double> ts = SortedTs(torus, math::Ray{{2.5, 0, 0}, {-1, 0, 0}});
    REQUIRE(ts.size() == 3);
    REQUIRE(ts[0] == Approx(1));
    LocalHit hits[8];
    REQUIRE(torus.Hits(math::Ray{{-10, 0, 0}, {1, 0, 0}}, 0, 8, hits, 8) == 1);
    // x^2 + y^2 - z^2 (a double cone) through its apex: the gradient vanishes there, and the
    // normal is POV-Ray's +x.
    const PolyShape cone(MakePoly(2, {{{2, 0, 0}, 1}, {{0, 2, 0}, 1}, {{0, 0, 2}, -1}}, true));
    const int n = cone.Hits(math::Ray{{-1, 0, 0}, {1, 0, 0}}, 0, math::kInfinity, hits, 8);
    REQUIRE(n == 1);
    REQUIRE(hits[0].t == Approx(1));
    REQUIRE(hits[0].n == glm::dvec3(1, 0, 0));
}
