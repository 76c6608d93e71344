#include "renderer/nurbs/tessellate.h"

#include <random>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc::nurbs;

namespace {

// Largest distance between the triangle grid and the surface, sampled at points inside each
// triangle (barycentric (u,v) interpolation compared with the true surface point is an upper
// bound proxy; here we measure the true distance of the triangle point to the surface point at
// the same parameters, which bounds the chordal deviation from above).
double GridDeviation(const Surface& s, const Tessellation& t) {
    double worst = 0;
    for (std::size_t k = 0; k < t.indices.size(); k += 3) {
        const auto a = t.indices[k], b = t.indices[k + 1], c = t.indices[k + 2];
        for (double wa : {1.0 / 3, 0.5, 0.0})
            for (double wb : {1.0 / 3, 0.5, 0.0}) {
                const double wc = 1 - wa - wb;
                if (wc < 0) continue;
                const glm::dvec3 p = wa * t.points[a] + wb * t.points[b] + wc * t.points[c];
                const glm::dvec2 uv = wa * t.uv[a] + wb * t.uv[b] + wc * t.uv[c];
                worst = std::max(worst, glm::length(p - s.Evaluate(uv.x, uv.y)));
            }
    }
    return worst;
}

}  // namespace

TEST_CASE("nurbs.tessellate: grid structure, span lines and winding", "[nurbs]") {
    const Surface s = MakeTorus(2.0, 0.5);
    const Tessellation t = Tessellate(s, {3, 2});
    // 4 spans per direction (the circle's double knots), plus the closing vertex.
    REQUIRE(t.verticesU == 4 * 3 + 1);
    REQUIRE(t.verticesV == 4 * 2 + 1);
    REQUIRE(t.points.size() == std::size_t(t.verticesU * t.verticesV));
    REQUIRE(t.indices.size() == std::size_t((t.verticesU - 1) * (t.verticesV - 1) * 6));
    for (double knot : s.BreaksU()) {
        bool found = false;
        for (int i = 0; i < t.verticesU; ++i) found |= t.uv[i].x == knot;
        REQUIRE(found);
    }
    for (std::size_t k = 0; k < t.indices.size(); k += 3) {
        const auto a = t.indices[k], b = t.indices[k + 1], c = t.indices[k + 2];
        const glm::dvec3 n = glm::cross(t.points[b] - t.points[a], t.points[c] - t.points[a]);
        REQUIRE(glm::dot(n, t.normals[a] + t.normals[b] + t.normals[c]) > 0);
    }
    for (const auto& n : t.normals) REQUIRE(std::abs(glm::length(n) - 1) <= 1e-12);
}

TEST_CASE("nurbs.tessellate: ChooseResolution meets the chordal tolerance", "[nurbs]") {
    std::vector<Surface> surfaces{MakeSphere(1.0), MakeTorus(3.0, 1.0)};
    for (int seed = 0; seed < 20; ++seed) {
        std::mt19937_64 rng(8000 + seed);
        surfaces.push_back(
            testing::RandomSurface(rng, 2 + seed % 5, 2 + (seed / 5) % 5, 6, 6, true, 1, 1));
    }
    for (const auto& pot : testing::LoadTeaset(testing::TestData("teaset/teapot.txt")))
        surfaces.push_back(pot);
    for (int seed = 0; seed < 10; ++seed) {  // rational, weights in [0.1, 10]
        std::mt19937_64 rng(8100 + seed);
        surfaces.push_back(testing::RandomSurface(rng, 3 + seed % 3, 3, 5, 5, true, 0.1, 10));
    }
    const std::size_t firstRandomRational = surfaces.size() - 10;
    int cases = 0, checked = 0;
    for (double tol : {1e-1, 1e-2, 1e-3}) {
        for (std::size_t k = 0; k < surfaces.size(); ++k) {
            // The random rational nets need huge grids at 1e-3: keep the test fast.
            if (k >= firstRandomRational && tol < 1e-2) continue;
            const Resolution r = ChooseResolution(surfaces[k], tol, 4096);
            const Tessellation t = Tessellate(surfaces[k], r, 1u << 20);
            const std::size_t spansU = surfaces[k].BreaksU().size() - 1,
                              spansV = surfaces[k].BreaksV().size() - 1;
            // Extreme rational nets can ask for more than the vertex budget allows.
            const bool honoured = t.verticesU == int(spansU * r.perSpanU + 1) &&
                                  t.verticesV == int(spansV * r.perSpanV + 1);
            ++cases;
            if (!honoured) continue;
            ++checked;
            const double dev = GridDeviation(surfaces[k], t);
            INFO("surface " << k << " tol " << tol << " res " << r.perSpanU << "x" << r.perSpanV
                            << " deviation " << dev);
            REQUIRE(dev <= tol);
        }
    }
    REQUIRE(checked >= cases * 9 / 10);
    // Finer tolerance never gives a coarser grid.
    const Resolution coarse = ChooseResolution(surfaces[1], 1e-1),
                     fine = ChooseResolution(surfaces[1], 1e-3);
    REQUIRE(fine.perSpanU > coarse.perSpanU);
    REQUIRE(fine.perSpanV > coarse.perSpanV);
}

TEST_CASE("nurbs.tessellate: vertex budget and render range are honoured", "[nurbs]") {
    Surface s = MakeSphere(1.0);
    s.SetRange({0.1, 0.6}, {0.25, 0.9});
    const Tessellation t = Tessellate(s, {1000, 1000}, 10000);
    REQUIRE(t.points.size() <= 10000);
    REQUIRE(t.points.size() > 1000);
    REQUIRE(t.uv.front() == glm::dvec2(0.1, 0.25));
    REQUIRE(t.uv.back() == glm::dvec2(0.6, 0.9));
    const Tessellation bad = Tessellate(Surface(), {4, 4});
    REQUIRE(bad.points.empty());
    const Resolution r = ChooseResolution(s, std::nan(""), 16);
    REQUIRE(r.perSpanU == 16);
}

TEST_CASE("nurbs.tessellate: positions only, into reused storage, are the same bits", "[nurbs]") {
    // The seed map draws positions only; its points must be the ones the full path gives, bit
    // for bit, or its images would change.
    std::mt19937_64 rng(7);
    const std::vector<Surface> surfaces = {MakeTorus(2.0, 0.5), MakeSphere(1.5),
                                           testing::RandomSurface(rng, 4, 3, 9, 7, true, 0.2, 5.0),
                                           testing::RandomSurface(rng, 6, 6, 8, 8, false, 1, 1)};
    Tessellation reused;
    for (const Surface& s : surfaces) {
        const Tessellation full = Tessellate(s, {5, 3});
        TessellateOptions positions;
        positions.normals = false;
        Tessellate(s, {5, 3}, positions, &reused);
        REQUIRE(reused.verticesU == full.verticesU);
        REQUIRE(reused.verticesV == full.verticesV);
        CHECK(reused.normals.empty());
        CHECK(reused.indices == full.indices);
        REQUIRE(reused.points.size() == full.points.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < full.points.size(); ++i)
            if (reused.points[i] != full.points[i] || reused.uv[i] != full.uv[i]) ++differ;
        CHECK(differ == 0);
    }
}

TEST_CASE("nurbs.tessellate: spans left out are neither evaluated nor triangulated", "[nurbs]") {
    std::mt19937_64 rng(11);
    const Surface s = testing::RandomSurface(rng, 4, 4, 7, 6, true, 1, 1);  // 4 x 3 spans
    const Tessellation full = Tessellate(s, {2, 2});
    TessellateOptions some;
    some.normals = false;
    int asked = 0;
    some.keepSpan = [&](int iu, int iv) {
        ++asked;
        return iu == 1 && iv == 2;  // one span of twelve
    };
    Tessellation t;
    Tessellate(s, {2, 2}, some, &t);
    CHECK(asked == (full.verticesU - 1) * (full.verticesV - 1));  // once per cell
    REQUIRE(t.verticesU == full.verticesU);
    REQUIRE(t.verticesV == full.verticesV);
    // 2 x 2 cells of two triangles, each the full grid's triangle.
    REQUIRE(t.indices.size() == 2 * 2 * 6);
    for (std::uint32_t i : t.indices) {
        const glm::dvec2 uv = t.uv[i];
        CHECK(t.points[i] == full.points[i]);
        CHECK(uv.x >= s.BreaksU()[1]);
        CHECK(uv.x <= s.BreaksU()[2]);
        CHECK(uv.y >= s.BreaksV()[2]);
    }
    // Every vertex no kept cell uses stays unevaluated.
    std::vector<char> used(t.points.size(), 0);
    for (std::uint32_t i : t.indices) used[i] = 1;
    for (std::size_t i = 0; i < t.points.size(); ++i)
        if (!used[i]) CHECK(t.points[i] == glm::dvec3(0));
}
