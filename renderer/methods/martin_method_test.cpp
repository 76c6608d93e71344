// Martin et al. 2000 against clip at a tight tolerance: exact sphere, torus, the teapot; the
// refinement criterion; determinism across threads; poles, collapsed edges and folds.
#include <catch2/catch.hpp>

#include <random>

#include "renderer/methods/baseline_test_support.h"
#include "renderer/methods/martin_method.h"

using namespace nsc;
using namespace nsc::render;
using namespace nsc::render::testing;

TEST_CASE("martin: the curvature criterion refines curved spans only, exactly",
          "[methods][martin]") {
    // A bicubic plane patch with evenly spaced control points: A = 0, nothing to insert.
    std::vector<glm::dvec4> flat;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) flat.push_back({i, j, 0.0, 1.0});
    const nurbs::Surface plane(4, 4, 4, 4, {}, {}, flat);
    CHECK(MartinRefinementKnots(plane, true, 1.0, 64).empty());
    CHECK(MartinRefinementKnots(plane, false, 1.0, 64).empty());
    // A curved patch gets knots, more for a larger C, all inside the span.
    std::vector<glm::dvec4> bent = flat;
    for (auto& p : bent) p.z = (p.x - 1.5) * (p.x - 1.5);
    const nurbs::Surface bowl(4, 4, 4, 4, {}, {}, bent);
    const auto k1 = MartinRefinementKnots(bowl, true, 1.0, 64);
    const auto k4 = MartinRefinementKnots(bowl, true, 4.0, 64);
    CHECK(!k1.empty());
    CHECK(k4.size() > k1.size());
    CHECK(MartinRefinementKnots(bowl, false, 1.0, 64).empty());  // straight along v
    for (double k : k4) CHECK((k > 0 && k < 1));
    CHECK(MartinRefinementKnots(bowl, true, 1e6, 5).size() == 5u);  // the cap holds

    // Refinement of an exact sphere is exact (kernel knot insertion) and flattens the pieces.
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.3));
    scene.Place(0, glm::dmat4(1.0));
    MartinMethod coarse(MartinOptions{0.5}), fine(MartinOptions{4.0});
    coarse.Build(scene.instances);
    fine.Build(scene.instances);
    const PieceSet* pc = coarse.Pieces(&scene.surfaces[0]);
    const PieceSet* pf = fine.Pieces(&scene.surfaces[0]);
    REQUIRE(pc);
    REQUIRE(pf);
    CHECK(pf->PieceCount() > pc->PieceCount());
    CHECK(pc->PieceCount() > 8);  // more than the 4x2 spans of the unrefined sphere
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(0, 1);
    for (int i = 0; i < 200; ++i) {
        const double u = uni(rng), v = uni(rng);
        const int k = pf->FindPiece(u, v);
        REQUIRE(k >= 0);
        const glm::dvec3 a = pf->Piece(k).Evaluate(u, v), b = scene.surfaces[0].Evaluate(u, v);
        CHECK(glm::length(a - b) < 1e-12);
        CHECK(std::abs(glm::length(a) - 1.3) < 1e-12);
    }
}

TEST_CASE("martin agrees with clip on the exact sphere and torus", "[methods][martin]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Add(nurbs::MakeTorus(1.2, 0.35));
    scene.Place(0, glm::dmat4(1.0));
    scene.Place(1, Translate({2.2, -0.3, 1.0}));
    MartinMethod martin;
    martin.Build(scene.instances);
    MethodCounters counters;
    const Comparison c = CompareImage(scene, martin, LookAt({0.5, 2.0, -7.0}, {0.8, 0, 0.5}), 160,
                                      120, 1e-6, &counters);
    INFO("ref hits " << c.refHits << " hits " << c.hits << " silhouette " << c.silhouette
                     << " disagree away " << c.disagreeAway << " at silhouettes "
                     << c.disagreeSilhouette << " bad points away " << c.pointBadAway << " worst "
                     << c.worstAway << " uv " << c.worstUvAway << " starts "
                     << counters["martin.starts"] << " grew " << counters["martin.grew"] << " left "
                     << counters["martin.left_domain"] << " maxiter " << counters["martin.maxiter"]
                     << " jitters " << counters["martin.jitters"]);
    CHECK(c.refHits > 1200);
    // Martin's known weak spot (holes where Newton bounces out of every leaf) is rare on these
    // smooth, flattened surfaces: at most 0.5 % of the hits away from silhouettes.
    CHECK(c.disagreeAway <= c.refHits / 200);
    // A converged Newton is exact, but where the nearest root lies beside the torus' v seam
    // Newton from its leaf's midpoint steps out of the domain (a miss) and a farther leaf's root
    // wins: Martin's weak spot at domain edges. It stays below 1 % of the hits.
    CHECK(c.pointBadAway <= c.hits / 100);
    CHECK(c.worstUvAway < 1e-6);
    CHECK(counters["martin.rays"] > 0);
    CHECK(counters["martin.starts"] >= counters["martin.hits"]);
}

TEST_CASE("martin on the teapot: patch borders and the collapsed lid", "[methods][martin]") {
    Scene scene;
    AddTeapot(&scene);
    MartinMethod martin;
    martin.Build(scene.instances);
    MethodCounters counters;
    const Comparison c = CompareImage(scene, martin, LookAt({1.5, 5.0, -7.0}, {0, 1.2, 0}, 0.8),
                                      128, 96, 1e-6, &counters);
    INFO("ref hits " << c.refHits << " hits " << c.hits << " silhouette " << c.silhouette
                     << " disagree away " << c.disagreeAway << " at silhouettes "
                     << c.disagreeSilhouette << " bad points away " << c.pointBadAway << " worst "
                     << c.worstAway << " uv " << c.worstUvAway << " grew "
                     << counters["martin.grew"] << " left " << counters["martin.left_domain"]
                     << " maxiter " << counters["martin.maxiter"] << " jitters "
                     << counters["martin.jitters"]);
    CHECK(c.refHits > 2000);
    CHECK(c.disagreeAway <= c.refHits / 100);
    // Wrong roots away from silhouettes (a farther root where the leaf of the nearest one fails)
    // are rare.
    CHECK(c.pointBadAway <= c.hits / 200);
    CHECK(c.worstUvAway < 1e-6);
}

TEST_CASE("martin: images do not depend on the thread count", "[methods][martin]") {
    Scene scene;
    AddTeapot(&scene);
    scene.Add(nurbs::MakeSphere(0.6));
    scene.Place(int(scene.surfaces.size()) - 1, Translate({0, 3.2, 0}));
    MartinOptions o;
    o.batchCounters = true;
    MartinMethod martin(o);
    martin.Build(scene.instances);
    const scene::Camera cam = LookAt({1.5, 5.0, -7.0}, {0, 1.5, 0}, 0.8);
    const auto one = RenderAnswers(scene, martin, cam, 64, 48, 1);
    const auto two = RenderAnswers(scene, martin, cam, 64, 48, 2);
    int hits = 0, differ = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        hits += one[i].hit;
        if (one[i].hit != two[i].hit || one[i].instance != two[i].instance ||
            one[i].h.t != two[i].h.t || one[i].h.uv != two[i].h.uv)
            ++differ;
    }
    CHECK(hits > 300);
    CHECK(differ == 0);
}

TEST_CASE("martin: batched counters add up to the unbatched ones", "[methods][martin]") {
    Scene scene;
    scene.Add(nurbs::MakeTorus(1.0, 0.4));
    scene.Place(0, glm::dmat4(1.0));
    MartinOptions ob;
    ob.batchCounters = true;
    MartinMethod plain, batched(ob);
    plain.Build(scene.instances);
    batched.Build(scene.instances);
    const CameraProjection proj(LookAt({0, 2, -4}, {0, 0, 0}));
    MethodCounters a, b;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            const WorldRay r = proj.RayThrough(x + 0.5, y + 0.5, 20, 20);
            NurbsHit h;
            plain.Intersect(scene.instances[0], r, 1e-9, HUGE_VAL, &h, a);
            batched.Intersect(scene.instances[0], r, 1e-9, HUGE_VAL, &h, b);
        }
    CHECK(b.empty());  // nothing reaches the map before the flush
    batched.FlushCounters(b);
    CHECK(a == b);
    CHECK(a["martin.rays"] == 400u);
    MethodCounters none;
    batched.FlushCounters(none);  // flushed once: nothing left
    CHECK(none.empty());
}

TEST_CASE("martin: poles, collapsed edges and folds never crash; hits are true roots",
          "[methods][martin]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    std::mt19937_64 rng(41);
    for (int i = 0; i < 4; ++i)  // folded random surfaces with extreme weights
        scene.Add(nurbs::testing::RandomSurface(rng, 3 + i % 2, 4 - i % 2, 6, 5, true, 0.05, 20.0));
    for (int i = 0; i < int(scene.surfaces.size()); ++i) scene.Place(i, glm::dmat4(1.0));
    AddTeapot(&scene);
    MartinMethod martin;
    martin.Build(scene.instances);
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    ClipMethod clip(tight);
    clip.Build(scene.instances);
    MethodCounters c;
    std::uniform_real_distribution<double> uni(-1, 1);
    int hits = 0, farther = 0;
    auto check = [&](const NurbsInstance& in, const WorldRay& ray) {
        NurbsHit h;
        if (!martin.Intersect(in, ray, 1e-9, HUGE_VAL, &h, c)) return;
        ++hits;
        REQUIRE(std::isfinite(h.t));
        const glm::dvec3 p = ray.origin + h.t * ray.direction;
        const glm::dvec3 s =
            glm::dvec3(in.worldFromObject * glm::dvec4(in.surface->Evaluate(h.uv.x, h.uv.y), 1));
        const double diag = glm::length(in.surface->HullBounds().Diagonal());
        CHECK(glm::length(p - s) < 1e-6 * diag);  // a genuine root ...
        const auto roots = clip.AllRoots(in, ray, 1e-9, HUGE_VAL);
        REQUIRE(!roots.empty());  // ... that clip finds too
        CHECK(h.t >=
              roots.front().t - 1e-7 * (1 + roots.front().t));  // never nearer than the nearest
        if (h.t > roots.front().t + 1e-7 * (1 + roots.front().t)) ++farther;
    };
    // Rays straight at the sphere's poles and near them, and along the collapsed teapot lid axis.
    for (double e : {0.0, 1e-12, 1e-7, 1e-3}) {
        check(scene.instances[0], WorldRay{{e, 3, -e}, {0, -1, 0}});
        check(scene.instances[0], WorldRay{{e, -3, e}, {0, 1, 0}});
        for (std::size_t k = 5; k < scene.instances.size(); ++k)
            check(scene.instances[k], WorldRay{{e, 5, e}, {0, -1, 0}});
    }
    // Random rays at the folded surfaces, and degenerate rays (zero and NaN directions).
    for (int i = 0; i < 400; ++i) {
        const glm::dvec3 o(uni(rng) * 4, uni(rng) * 4, -4), at(uni(rng), uni(rng), uni(rng));
        check(scene.instances[1 + i % 4], WorldRay{o, at - o});
    }
    NurbsHit h;
    CHECK_FALSE(
        martin.Intersect(scene.instances[0], WorldRay{{0, 0, -3}, {0, 0, 0}}, 0, HUGE_VAL, &h, c));
    CHECK_FALSE(martin.Intersect(scene.instances[0], WorldRay{{0, 0, -3}, {NAN, 0, 1}}, 0, HUGE_VAL,
                                 &h, c));
    INFO("hits " << hits << " farther roots " << farther << " jitters " << c["martin.jitters"]);
    CHECK(hits > 50);
    // A farther root on a fold is martin's known weakness (docs/method.md §4), shown, not
    // hidden: it stays a minority of the hits (21 of 174 when this bound was set).
    WARN("martin on folds: " << farther << " of " << hits << " hits are a farther root");
    CHECK(farther * 4 < hits);
}

TEST_CASE("the fixed-degree final point matches the kernel's evaluator", "[methods][martin]") {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int trial = 0; trial < 16; ++trial) {
        const nurbs::Surface s = nurbs::testing::RandomSurface(
            rng, 2 + trial % 4, 2 + (trial / 4) % 4, 6, 6, true, 0.2, 5.0);
        const PieceSet set(s);
        REQUIRE(set.PieceCount() > 0);
        for (int i = 0; i < 50; ++i) {
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            const double u = ur.x + uni(rng) * (ur.y - ur.x), v = vr.x + uni(rng) * (vr.y - vr.x);
            const nurbs::BezierPatch& p = set.Piece(set.FindPiece(u, v));
            const glm::dvec4 a = EvaluatePieceHomogeneous(p, u, v), b = p.EvaluateHomogeneous(u, v);
            const glm::dvec4 c = s.EvaluateHomogeneous(u, v);
            CHECK(glm::length(a - b) < 1e-12 * (1 + glm::length(b)));
            CHECK(glm::length(glm::dvec3(a) / a.w - glm::dvec3(c) / c.w) < 1e-10);
        }
    }
}
