#include "renderer/nurbs/surface.h"

#include <random>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "renderer/nurbs/test_support.h"

using namespace nsc::nurbs;

namespace {

// Brute-force reference: Cox-de Boor recursion, independent of A2.2.
double CoxDeBoor(const std::vector<double>& U, int i, int p, double u, int n) {
    if (p == 0) {
        if (U[i] <= u && u < U[i + 1]) return 1.0;
        // The domain end belongs to the last non-empty span.
        if (u == U[n + 1] && U[i] < U[i + 1] && U[i + 1] == U[n + 1]) return 1.0;
        return 0.0;
    }
    double a = 0, b = 0;
    if (U[i + p] > U[i]) a = (u - U[i]) / (U[i + p] - U[i]) * CoxDeBoor(U, i, p - 1, u, n);
    if (U[i + p + 1] > U[i + 1])
        b = (U[i + p + 1] - u) / (U[i + p + 1] - U[i + 1]) * CoxDeBoor(U, i + 1, p - 1, u, n);
    return a + b;
}

glm::dvec3 Reference(const Surface& s, double u, double v) {
    glm::dvec4 sum(0);
    for (int j = 0; j < s.CountV(); ++j) {
        const double nv = CoxDeBoor(s.KnotsV(), j, s.DegreeV(), v, s.CountV() - 1);
        if (nv == 0) continue;
        for (int i = 0; i < s.CountU(); ++i)
            sum += CoxDeBoor(s.KnotsU(), i, s.DegreeU(), u, s.CountU() - 1) * nv *
                   s.ControlPointW(i, j);
    }
    return glm::dvec3(sum) / sum.w;
}

double Dist(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::length(a - b);
}

}  // namespace

TEST_CASE("nurbs.surface: evaluation matches Cox-de Boor on random rational surfaces", "[nurbs]") {
    for (int seed = 0; seed < 150; ++seed) {
        std::mt19937_64 rng(seed);
        const int ou = 2 + seed % 9, ov = 2 + (seed / 9) % 9;
        const Surface s = testing::RandomSurface(rng, ou, ov, ou + int(rng() % 5),
                                                 ov + int(rng() % 5), seed % 4 != 0);
        std::uniform_real_distribution<double> fu(s.UDomain().x, s.UDomain().y),
            fv(s.VDomain().x, s.VDomain().y);
        for (int k = 0; k < 20; ++k) {
            const double u = k == 0 ? s.UDomain().x : k == 1 ? s.UDomain().y : fu(rng);
            const double v = k == 0 ? s.VDomain().x : k == 1 ? s.VDomain().y : fv(rng);
            const glm::dvec3 a = s.Evaluate(u, v), b = Reference(s, u, v);
            INFO("seed " << seed << " orders " << ou << "," << ov << " u " << u << " v " << v);
            REQUIRE(Dist(a, b) <= 1e-12 * std::max(1.0, glm::length(b)));
            const SurfaceDerivs d = s.EvaluateDerivs(u, v, 2);
            REQUIRE(Dist(d.S, a) <= 1e-12 * std::max(1.0, glm::length(a)));
        }
    }
}

TEST_CASE("nurbs.surface: first and second derivatives match finite differences", "[nurbs]") {
    for (int seed = 0; seed < 120; ++seed) {
        std::mt19937_64 rng(500 + seed);
        const int ou = 2 + seed % 9, ov = 2 + (seed / 3) % 9;
        // Moderate weights keep the finite differences themselves accurate.
        const Surface s = testing::RandomSurface(rng, ou, ov, ou + 2, ov + 2, true, 0.2, 5);
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        for (int k = 0; k < 10; ++k) {
            // A point well inside one span pair, so the surface is smooth around it.
            const auto bu = s.BreaksU(), bv = s.BreaksV();
            const std::size_t a = rng() % (bu.size() - 1), b = rng() % (bv.size() - 1);
            const double u = bu[a] + (0.2 + 0.6 * uni(rng)) * (bu[a + 1] - bu[a]);
            const double v = bv[b] + (0.2 + 0.6 * uni(rng)) * (bv[b + 1] - bv[b]);
            const double hu = 1e-5 * (bu[a + 1] - bu[a]), hv = 1e-5 * (bv[b + 1] - bv[b]);
            const SurfaceDerivs d = s.EvaluateDerivs(u, v, 2);
            const HomogeneousDerivs h = s.EvaluateHomogeneousDerivs(u, v, 2);
            // The first-order fast path agrees with the general A3.6 path.
            const HomogeneousDerivs h1 = s.EvaluateHomogeneousDerivs(u, v, 1);
            REQUIRE(glm::length(h1.S - h.S) <= 1e-13 * std::max(1.0, glm::length(h.S)));
            REQUIRE(glm::length(h1.Su - h.Su) <= 1e-12 * std::max(1.0, glm::length(h.Su)));
            REQUIRE(glm::length(h1.Sv - h.Sv) <= 1e-12 * std::max(1.0, glm::length(h.Sv)));
            REQUIRE(h1.Suv == glm::dvec4(0));
            auto E = [&](double x, double y) { return s.Evaluate(x, y); };
            auto H = [&](double x, double y) { return s.EvaluateHomogeneous(x, y); };
            const glm::dvec3 fu = (E(u + hu, v) - E(u - hu, v)) / (2 * hu);
            const glm::dvec3 fv = (E(u, v + hv) - E(u, v - hv)) / (2 * hv);
            // Second differences need a larger step: their roundoff grows as eps / h^2.
            const double gu = 1e-3 * (bu[a + 1] - bu[a]), gv = 1e-3 * (bv[b + 1] - bv[b]);
            const glm::dvec3 fuu = (E(u + gu, v) - 2.0 * E(u, v) + E(u - gu, v)) / (gu * gu);
            const glm::dvec3 fvv = (E(u, v + gv) - 2.0 * E(u, v) + E(u, v - gv)) / (gv * gv);
            const glm::dvec3 fuv =
                (E(u + gu, v + gv) - E(u + gu, v - gv) - E(u - gu, v + gv) + E(u - gu, v - gv)) /
                (4 * gu * gv);
            const glm::dvec4 hfu = (H(u + hu, v) - H(u - hu, v)) / (2 * hu);
            const glm::dvec4 hfv = (H(u, v + hv) - H(u, v - hv)) / (2 * hv);
            const double s1 = std::max({1.0, glm::length(d.Su), glm::length(d.Sv)});
            const double s2 =
                std::max({1.0, glm::length(d.Suu), glm::length(d.Svv), glm::length(d.Suv), s1});
            INFO("seed " << seed << " orders " << ou << "," << ov << " u " << u << " v " << v);
            REQUIRE(Dist(fu, d.Su) <= 1e-5 * s1);
            REQUIRE(Dist(fv, d.Sv) <= 1e-5 * s1);
            REQUIRE(glm::length(hfu - h.Su) <= 1e-5 * std::max(1.0, glm::length(h.Su)));
            REQUIRE(glm::length(hfv - h.Sv) <= 1e-5 * std::max(1.0, glm::length(h.Sv)));
            REQUIRE(Dist(fuu, d.Suu) <= 1e-3 * s2);
            REQUIRE(Dist(fvv, d.Svv) <= 1e-3 * s2);
            REQUIRE(Dist(fuv, d.Suv) <= 1e-3 * s2);
        }
    }
}

TEST_CASE("nurbs.surface: knot insertion and refinement leave the surface unchanged", "[nurbs]") {
    for (int seed = 0; seed < 150; ++seed) {
        std::mt19937_64 rng(2000 + seed);
        const int ou = 2 + seed % 9, ov = 2 + (seed / 9) % 9;
        const Surface s = testing::RandomSurface(rng, ou, ov, ou + int(rng() % 4),
                                                 ov + int(rng() % 4), seed % 5 != 0);
        std::uniform_real_distribution<double> fu(s.UDomain().x, s.UDomain().y),
            fv(s.VDomain().x, s.VDomain().y);
        Surface r = s;
        // Random values, existing knots (raises multiplicity) and repeated insertions.
        for (int k = 0; k < 3; ++k) r = r.InsertKnotU(fu(rng), 1 + int(rng() % ou));
        r = r.InsertKnotU(s.KnotsU()[ou + int(rng() % (s.CountU() - ou + 1))], 2);
        for (int k = 0; k < 3; ++k) r = r.InsertKnotV(fv(rng), 1 + int(rng() % ov));
        std::vector<double> X{fv(rng), fv(rng), fv(rng)};
        std::sort(X.begin(), X.end());
        r = r.RefineKnotsV(X);
        REQUIRE(r.CountU() > s.CountU());
        REQUIRE(r.CountV() >= s.CountV() + 3);
        REQUIRE(r.KnotsU().size() == std::size_t(r.CountU() + ou));
        REQUIRE(std::is_sorted(r.KnotsU().begin(), r.KnotsU().end()));
        REQUIRE(std::is_sorted(r.KnotsV().begin(), r.KnotsV().end()));
        for (int k = 0; k < 40; ++k) {
            const double u = fu(rng), v = fv(rng);
            const glm::dvec3 a = s.Evaluate(u, v), b = r.Evaluate(u, v);
            INFO("seed " << seed << " u " << u << " v " << v << " |a| " << glm::length(a));
            REQUIRE(Dist(a, b) <= 1e-12 * std::max(1.0, glm::length(a)));
        }
    }
}

TEST_CASE("nurbs.surface: Bezier decomposition reproduces the surface, orders 2..10", "[nurbs]") {
    for (int seed = 0; seed < 150; ++seed) {
        std::mt19937_64 rng(3000 + seed);
        const int ou = 2 + seed % 9, ov = 2 + (seed / 9) % 9;
        const Surface s = testing::RandomSurface(rng, ou, ov, ou + int(rng() % 5),
                                                 ov + int(rng() % 5), seed % 4 != 0);
        const auto patches = s.DecomposeBezier();
        const auto bu = s.BreaksU(), bv = s.BreaksV();
        REQUIRE(patches.size() == (bu.size() - 1) * (bv.size() - 1));
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        for (const BezierPatch& b : patches) {
            REQUIRE(b.degreeU == ou - 1);
            REQUIRE(b.degreeV == ov - 1);
            REQUIRE(b.u0 == bu[b.spanU]);
            REQUIRE(b.v1 == bv[b.spanV + 1]);
            const Bounds3 hull = b.HullBounds();
            for (int k = 0; k < 8; ++k) {
                const double u = b.u0 + (k == 0 ? 0.0 : k == 1 ? 1.0 : uni(rng)) * (b.u1 - b.u0);
                const double v = b.v0 + (k == 0 ? 0.0 : k == 1 ? 1.0 : uni(rng)) * (b.v1 - b.v0);
                const glm::dvec3 a = s.Evaluate(u, v), c = b.Evaluate(u, v);
                INFO("seed " << seed << " u " << u << " v " << v);
                REQUIRE(Dist(a, c) <= 1e-12 * std::max(1.0, glm::length(a)));
                const double eps = 1e-12 * std::max(1.0, glm::length(hull.Diagonal()));
                REQUIRE(c.x >= hull.lo.x - eps);
                REQUIRE(c.y <= hull.hi.y + eps);
            }
        }
    }
}

TEST_CASE("nurbs.surface: hull bounds contain sampled points", "[nurbs]") {
    for (int seed = 0; seed < 50; ++seed) {
        std::mt19937_64 rng(4000 + seed);
        const Surface s = testing::RandomSurface(rng, 4, 3, 7, 6);
        Bounds3 b = s.HullBounds();
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        for (int k = 0; k < 100; ++k) {
            const glm::dvec2 ud = s.UDomain(), vd = s.VDomain();
            const glm::dvec3 p =
                s.Evaluate(ud.x + uni(rng) * (ud.y - ud.x), vd.x + uni(rng) * (vd.y - vd.x));
            b.lo -= glm::dvec3(1e-12);
            b.hi += glm::dvec3(1e-12);
            REQUIRE(b.Contains(p));
        }
    }
}

TEST_CASE("nurbs.surface: invalid data is rejected with a message naming the field", "[nurbs]") {
    std::vector<glm::dvec4> pts(16, glm::dvec4(0, 0, 0, 1));
    auto check = [&](int ou, int ov, int nu, int nv, std::vector<double> ku, std::vector<double> kv,
                     const std::vector<glm::dvec4>& p, glm::dvec2 ur = {0, 0},
                     glm::dvec2 vr = {0, 0}) {
        return Surface::Check(ou, ov, nu, nv, ku, kv, p, ur, vr);
    };
    CHECK(check(4, 4, 4, 4, {}, {}, pts).empty());
    CHECK_THAT(check(1, 4, 4, 4, {}, {}, pts), Catch::Contains("order"));
    CHECK_THAT(check(17, 4, 17, 4, {}, {}, pts), Catch::Contains("order"));
    CHECK_THAT(check(4, 4, 3, 4, {}, {}, pts), Catch::Contains("size"));
    CHECK_THAT(check(4, 4, 4, 4, {0, 0, 0, 0, 1, 1, 1}, {}, pts), Catch::Contains("u_knots"));
    CHECK_THAT(check(4, 4, 4, 4, {}, {0, 0, 0, 1, 0.5, 1, 1, 1}, pts),
               Catch::Contains("v_knots") && Catch::Contains("non-decreasing"));
    CHECK_THAT(check(4, 4, 4, 4, {}, {0, 0, 0, 0, 0, 0, 0, 0}, pts), Catch::Contains("v_knots"));
    CHECK_THAT(check(4, 4, 4, 4, {0, 0, 0, 0, NAN, 1, 1, 1}, {}, pts),
               Catch::Contains("u_knots") && Catch::Contains("finite"));
    auto bad = pts;
    bad[5].w = 0;
    CHECK_THAT(check(4, 4, 4, 4, {}, {}, bad), Catch::Contains("weight"));
    bad[5] = glm::dvec4(INFINITY, 0, 0, 1);
    CHECK_THAT(check(4, 4, 4, 4, {}, {}, bad), Catch::Contains("finite"));
    CHECK_THAT(check(4, 4, 4, 4, {}, {}, std::vector<glm::dvec4>(15, glm::dvec4(1))),
               Catch::Contains("points"));
    CHECK_THAT(check(4, 4, 4, 4, {}, {}, pts, {0.5, 2}), Catch::Contains("u_range"));
    nsc::scene::NurbsPatch patch;
    patch.points = pts;
    patch.knotsU = patch.knotsV = {0, 0, 0, 0, 1, 1, 1, 1};
    patch.vRange = {0.7, 0.2};
    REQUIRE_THROWS_WITH(Surface(patch), Catch::Contains("v_range"));
    patch.vRange = {0.2, 0.7};
    const Surface ok(patch);
    CHECK(ok.VRange() == glm::dvec2(0.2, 0.7));
    // Out-of-domain and NaN parameters are clamped, never read out of bounds.
    CHECK(std::isfinite(ok.Evaluate(-5, NAN).x));
    CHECK(std::isfinite(ok.EvaluateDerivs(1e300, -1e300, 2).Suu.x));
}

TEST_CASE("nurbs.surface: knots repeated beyond the order evaluate, insert and decompose",
          "[nurbs]") {
    for (int seed = 0; seed < 60; ++seed) {
        std::mt19937_64 rng(9000 + seed);
        const int order = 2 + seed % 6, count = 2 * order + 2;
        // The start and an interior knot with multiplicity order + 1, the end clamped.
        std::vector<double> k;
        for (int i = 0; i < order + 1; ++i) k.push_back(0.0);
        for (int i = 0; i < order + 1; ++i) k.push_back(0.4);
        while (int(k.size()) < count + order) k.push_back(1.0);
        std::uniform_real_distribution<double> uni(-1, 1), lw(std::log(0.01), std::log(100.0));
        std::vector<glm::dvec4> pts(std::size_t(count) * order);
        for (auto& p : pts) p = glm::dvec4(uni(rng), uni(rng), uni(rng), std::exp(lw(rng)));
        std::vector<double> kv(2 * order, 0.0);
        std::fill(kv.begin() + order, kv.end(), 1.0);
        INFO("seed " << seed);
        REQUIRE(Surface::Check(order, order, count, order, k, kv, pts, {0, 0}, {0, 0}).empty());
        const Surface s(order, order, count, order, k, kv, pts);
        const Surface r = s.InsertKnotU(0.7, 2).InsertKnotU(0.2, 1);
        const auto patches = s.DecomposeBezier();
        REQUIRE(patches.size() == 2);  // [0, 0.4] and [0.4, 1] in u
        for (const BezierPatch& b : patches) {
            const double u = 0.5 * (b.u0 + b.u1), v = 0.3;
            REQUIRE(Dist(b.Evaluate(u, v), s.Evaluate(u, v)) <=
                    1e-12 * std::max(1.0, glm::length(s.Evaluate(u, v))));
        }
        std::uniform_real_distribution<double> d01(0, 1);
        for (int n = 0; n < 50; ++n) {
            const double u = n == 0 ? 0.0 : n == 1 ? 1.0 : n == 2 ? 0.4 : d01(rng), v = d01(rng);
            const glm::dvec3 a = s.Evaluate(u, v), b = Reference(s, u, v);
            REQUIRE(std::isfinite(a.x + a.y + a.z));
            REQUIRE(Dist(a, b) <= 1e-12 * std::max(1.0, glm::length(b)));
            REQUIRE(Dist(a, r.Evaluate(u, v)) <= 1e-12 * std::max(1.0, glm::length(b)));
            const SurfaceDerivs d = s.EvaluateDerivs(u, v, 2);
            REQUIRE(std::isfinite(d.Suu.x + d.Suv.y + d.Svv.z));
        }
    }
}
