#include "renderer/nurbs/primitives.h"

#include <random>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "renderer/nurbs/test_support.h"

using namespace nsc::nurbs;

TEST_CASE("nurbs.primitives: exact sphere stays at its radius, normals radial and unit",
          "[nurbs]") {
    for (double r : {1.0, 0.37, 12.5}) {
        const glm::dvec3 c(0.5, -2.0, 3.0);
        const Surface s = MakeSphere(r, c);
        REQUIRE(s.CountU() == 9);
        REQUIRE(s.CountV() == 5);
        REQUIRE(s.IsRational());
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> uni(0.0, 1.0);
        double worst = 0, worstN = 0;
        for (int k = 0; k < 20000; ++k) {
            // Include every knot, the seams and the poles exactly.
            const double u = k < 81 ? (k % 9) / 8.0 : uni(rng);
            const double v = k < 81 ? (k / 9) / 8.0 : uni(rng);
            const glm::dvec3 p = s.Evaluate(u, v);
            worst = std::max(worst, std::abs(glm::length(p - c) - r) / r);
            const glm::dvec3 n = s.Normal(u, v);
            worstN = std::max(worstN, glm::length(n - (p - c) / r));
        }
        INFO("radius " << r << " worst relative radius error " << worst << " normal " << worstN);
        REQUIRE(worst <= 1e-12);
        REQUIRE(worstN <= 1e-7);
    }
}

TEST_CASE("nurbs.primitives: sphere poles have finite, unit, outward normals", "[nurbs]") {
    const Surface s = MakeSphere(2.0);
    for (int k = 0; k <= 16; ++k) {
        const double u = k / 16.0;
        const glm::dvec3 south = s.Normal(u, 0.0), north = s.Normal(u, 1.0);
        INFO("u " << u << " south " << south.x << "," << south.y << "," << south.z);
        REQUIRE(std::abs(glm::length(south) - 1) <= 1e-12);
        REQUIRE(std::abs(glm::length(north) - 1) <= 1e-12);
        REQUIRE(glm::length(south - glm::dvec3(0, -1, 0)) <= 1e-9);
        REQUIRE(glm::length(north - glm::dvec3(0, 1, 0)) <= 1e-9);
        // The derivative really vanishes there: this exercises the limit branch.
        REQUIRE(glm::length(s.EvaluateDerivs(u, 0.0).Su) <= 1e-12);
    }
}

TEST_CASE("nurbs.primitives: exact torus stays on its tube, normals outward", "[nurbs]") {
    const double R = 3.0, r = 0.8;
    const Surface s = MakeTorus(R, r);
    REQUIRE(s.CountU() == 9);
    REQUIRE(s.CountV() == 9);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    double worst = 0, worstN = 0;
    for (int k = 0; k < 20000; ++k) {
        const double u = k < 81 ? (k % 9) / 8.0 : uni(rng);
        const double v = k < 81 ? (k / 9) / 8.0 : uni(rng);
        const glm::dvec3 p = s.Evaluate(u, v);
        const glm::dvec3 axisPoint = R * glm::normalize(glm::dvec3(p.x, 0, p.z));
        worst = std::max(worst, std::abs(glm::length(p - axisPoint) - r) / r);
        worstN = std::max(worstN, glm::length(s.Normal(u, v) - (p - axisPoint) / r));
    }
    INFO("worst relative tube error " << worst << " normal " << worstN);
    REQUIRE(worst <= 1e-12);
    REQUIRE(worstN <= 1e-9);
}

TEST_CASE(
    "nurbs.primitives: teapot collapsed edges have finite unit normals pointing the "
    "same way as their neighbourhood",
    "[nurbs]") {
    const auto pot = testing::LoadTeaset(testing::TestData("teaset/teapot.txt"));
    REQUIRE(pot.size() == 32);
    int degenerateSamples = 0;
    for (std::size_t k = 0; k < pot.size(); ++k) {
        const Surface& s = pot[k];
        for (int a = 0; a <= 8; ++a)
            for (int e = 0; e < 4; ++e) {
                const double t = a / 8.0;
                const double u = e == 0 ? t : e == 1 ? t : e == 2 ? 0.0 : 1.0;
                const double v = e == 0 ? 0.0 : e == 1 ? 1.0 : t;
                const SurfaceDerivs d = s.EvaluateDerivs(u, v, 2);
                const bool degenerate = glm::length(glm::cross(d.Su, d.Sv)) <= 1e-12;
                degenerateSamples += degenerate;
                const glm::dvec3 n = s.Normal(u, v);
                INFO("patch " << k << " u " << u << " v " << v);
                REQUIRE(std::isfinite(n.x + n.y + n.z));
                REQUIRE(std::abs(glm::length(n) - 1) <= 1e-12);
                // Compare with the regular normal a short way into the patch.
                const double uu = u + (u < 0.5 ? 1e-3 : -1e-3), vv = v + (v < 0.5 ? 1e-3 : -1e-3);
                const SurfaceDerivs di = s.EvaluateDerivs(uu, vv, 1);
                const glm::dvec3 ni = glm::normalize(glm::cross(di.Su, di.Sv));
                REQUIRE(glm::dot(n, ni) > 0.95);
            }
    }
    // The lid and bottom have collapsed edges: the limit path must actually have been taken.
    REQUIRE(degenerateSamples >= 9 * 4);
}

TEST_CASE("nurbs.primitives: random surfaces with collapsed edges have limit normals", "[nurbs]") {
    int checked = 0;
    for (int seed = 0; seed < 60; ++seed) {
        std::mt19937_64 rng(12000 + seed);
        const int ou = 2 + seed % 5, ov = 2 + (seed / 5) % 5;
        const Surface base = testing::RandomSurface(rng, ou, ov, ou + 2, ov + 1, true, 0.1, 10);
        // Even seeds collapse the first and last rows (poles, Su = 0 there), odd seeds the
        // first and last columns (Sv = 0).
        const bool rows = seed % 2 == 0;
        const int nu = base.CountU(), nv = base.CountV();
        std::vector<glm::dvec4> pts;
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                glm::dvec3 p = base.ControlPoint(i, j);
                if (rows && (j == 0 || j == nv - 1)) p = base.ControlPoint(0, j);
                if (!rows && (i == 0 || i == nu - 1)) p = base.ControlPoint(i, 0);
                pts.push_back(glm::dvec4(p, base.Weight(i, j)));
            }
        const Surface s(ou, ov, nu, nv, base.KnotsU(), base.KnotsV(), pts);
        const glm::dvec2 ud = s.UDomain(), vd = s.VDomain();
        for (int k = 1; k < 10; ++k) {
            const double t = k / 10.0;
            struct Probe {
                double u, v, du, dv;
            };
            const double hu = 1e-6 * (ud.y - ud.x), hv = 1e-6 * (vd.y - vd.x);
            const double ut = ud.x + t * (ud.y - ud.x), vt = vd.x + t * (vd.y - vd.x);
            const Probe probes[] = {rows ? Probe{ut, vd.x, 0, hv} : Probe{ud.x, vt, hu, 0},
                                    rows ? Probe{ut, vd.y, 0, -hv} : Probe{ud.y, vt, -hu, 0}};
            for (const Probe& p : probes) {
                const SurfaceDerivs d = s.EvaluateDerivs(p.u, p.v, 1);
                const glm::dvec3 n = s.Normal(p.u, p.v);
                INFO("seed " << seed << " orders " << ou << "," << ov << " u " << p.u << " v "
                             << p.v << " |SuxSv| " << glm::length(glm::cross(d.Su, d.Sv)));
                REQUIRE(std::isfinite(n.x + n.y + n.z));
                REQUIRE(std::abs(glm::length(n) - 1) <= 1e-12);
                // The collapse really happened: one partial vanishes on the edge.
                REQUIRE(std::min(glm::length(d.Su), glm::length(d.Sv)) <= 1e-9);
                // Same direction as the regular normal just inside the domain.
                const SurfaceDerivs in = s.EvaluateDerivs(p.u + p.du, p.v + p.dv, 1);
                const glm::dvec3 c = glm::cross(in.Su, in.Sv);
                if (glm::length(c) < 1e-14) continue;  // a singular point inside too
                REQUIRE(glm::dot(n, glm::normalize(c)) > 0.999);
                ++checked;
            }
        }
    }
    REQUIRE(checked > 60 * 18 * 9 / 10);
}
