#include "renderer/nurbs/bezier.h"

#include <random>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc::nurbs;

TEST_CASE("nurbs.bezier: de Casteljau subdivision is exact on both halves", "[nurbs]") {
    for (int seed = 0; seed < 100; ++seed) {
        std::mt19937_64 rng(6000 + seed);
        const int ou = 2 + seed % 9, ov = 2 + (seed / 9) % 9;
        const Surface s = testing::RandomSurface(rng, ou, ov, ou, ov);  // a single Bézier span
        const auto patches = s.DecomposeBezier();
        REQUIRE(patches.size() == 1);
        const BezierPatch& b = patches[0];
        std::uniform_real_distribution<double> uni(0.05, 0.95);
        const double su = b.u0 + uni(rng) * (b.u1 - b.u0), sv = b.v0 + uni(rng) * (b.v1 - b.v0);
        BezierPatch l, h, lv, hv;
        SubdivideU(b, su, &l, &h);
        SubdivideV(h, sv, &lv, &hv);
        REQUIRE(l.u1 == su);
        REQUIRE(h.u0 == su);
        REQUIRE(hv.v0 == sv);
        const BezierPatch sub = SubPatch(b, b.u0 + 0.25 * (b.u1 - b.u0), su, b.v0, sv);
        for (int k = 0; k < 30; ++k) {
            const double t = uni(rng), r = uni(rng);
            const BezierPatch* pieces[] = {&l, &h, &lv, &hv, &sub};
            for (const BezierPatch* p : pieces) {
                const double u = p->u0 + t * (p->u1 - p->u0), v = p->v0 + r * (p->v1 - p->v0);
                const glm::dvec3 a = s.Evaluate(u, v), c = p->Evaluate(u, v);
                INFO("seed " << seed << " u " << u << " v " << v);
                REQUIRE(glm::length(a - c) <= 1e-12 * std::max(1.0, glm::length(a)));
            }
        }
        // A Bézier patch turned back into a surface evaluates identically.
        const Surface back = Surface::FromBezier(hv);
        const double u = 0.5 * (hv.u0 + hv.u1), v = 0.5 * (hv.v0 + hv.v1);
        REQUIRE(glm::length(back.Evaluate(u, v) - s.Evaluate(u, v)) <=
                1e-12 * std::max(1.0, glm::length(s.Evaluate(u, v))));
    }
}
