// Tessellation against clip at a tight tolerance: the error follows the chordal tolerance and
// falls with density; determinism across threads; poles and collapsed edges.
#include <catch2/catch.hpp>

#include "renderer/methods/baseline_test_support.h"
#include "renderer/methods/mesh_method.h"

using namespace nsc;
using namespace nsc::render;
using namespace nsc::render::testing;

namespace {

Comparison Run(const Scene& scene, const MeshOptions& o, const scene::Camera& cam, int W, int H,
               double bound, MethodCounters* counters, std::size_t* triangles = nullptr) {
    MeshMethod mesh(o);
    mesh.Build(scene.instances);
    if (triangles) *triangles = mesh.TriangleCount();
    return CompareImage(scene, mesh, cam, W, H, bound, counters);
}

}  // namespace

TEST_CASE("mesh: error within the chordal tolerance on the sphere and torus", "[methods][mesh]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Add(nurbs::MakeTorus(1.2, 0.35));
    scene.Place(0, glm::dmat4(1.0));
    scene.Place(1, Translate({2.2, -0.3, 1.0}));
    const scene::Camera cam = LookAt({0.5, 2.0, -7.0}, {0.8, 0, 0.5});
    const double sceneDiag = scene.Diagonal();
    for (double tol : {1e-2, 1e-3}) {
        MeshOptions o;
        o.chordalTolerance = tol;
        MethodCounters counters;
        std::size_t tris = 0;
        const Comparison c = Run(scene, o, cam, 160, 120, 1.0, &counters, &tris);
        // The tolerance is relative to each surface's own hull diagonal; in scene units at most
        // tol × the largest surface diagonal.
        double surfDiag = 0;
        for (const auto& s : scene.surfaces)
            surfDiag = std::max(surfDiag, glm::length(s.HullBounds().Diagonal()));
        const double chord = tol * surfDiag / sceneDiag;
        INFO("tol " << tol << " triangles " << tris << " ref hits " << c.refHits << " hits "
                    << c.hits << " disagree away " << c.disagreeAway << " at silhouettes "
                    << c.disagreeSilhouette << " worst facing " << c.worstFacingAway << " worst "
                    << c.worstAway << " uv " << c.worstUvAway << " chord " << chord);
        CHECK(c.refHits > 1200);
        CHECK(c.disagreeAway == 0);
        // Where the ray meets the surface at |cos| >= 0.3 the distance along the ray is at most
        // the chordal error / 0.3 (plus the slope of the surface between the two points).
        CHECK(c.worstFacingAway <= chord / 0.3 * 1.5);
        CHECK(c.worstFacingAway > chord * 1e-3);  // and a mesh is not exact
        // Interpolated (u, v) evaluate to within about the chordal error of the triangle point.
        CHECK(c.worstUvAway <= 2 * chord);
        CHECK(counters["mesh.hits"] > 0);
    }
}

TEST_CASE("mesh: the teapot, error falls with density", "[methods][mesh]") {
    Scene scene;
    AddTeapot(&scene);
    const scene::Camera cam = LookAt({1.5, 5.0, -7.0}, {0, 1.2, 0}, 0.8);
    double worst[2] = {};
    int disagree[2] = {};
    std::size_t tris[2] = {};
    const int density[2] = {4, 16};
    for (int k = 0; k < 2; ++k) {
        MeshOptions o;
        o.segmentsPerSpan = density[k];
        MethodCounters counters;
        const Comparison c = Run(scene, o, cam, 128, 96, 1.0, &counters, &tris[k]);
        worst[k] = c.worstFacingAway;
        disagree[k] = c.disagreeAway;
        INFO("N " << density[k] << " triangles " << tris[k] << " ref hits " << c.refHits
                  << " disagree away " << c.disagreeAway << " worst facing " << c.worstFacingAway);
        CHECK(c.refHits > 2000);
        // Cracks / holes away from silhouettes only at coarse density, and rare.
        CHECK(c.disagreeAway <= c.refHits / 100);
    }
    CHECK(tris[1] == 16 * tris[0]);  // N×N per Bézier piece
    // Chordal error is quadratic in the segment length: 16x finer is far more accurate.
    CHECK(worst[1] < worst[0] / 4);
    CHECK(disagree[1] <= disagree[0]);
}

TEST_CASE("mesh: images do not depend on the thread count; poles do not crash", "[methods][mesh]") {
    Scene scene;
    AddTeapot(&scene);
    scene.Add(nurbs::MakeSphere(0.6));
    scene.Place(int(scene.surfaces.size()) - 1, Translate({0, 3.2, 0}));
    MeshOptions o;
    o.batchCounters = true;
    MeshMethod mesh(o);
    mesh.Build(scene.instances);
    const scene::Camera cam = LookAt({1.5, 5.0, -7.0}, {0, 1.5, 0}, 0.8);
    const auto one = RenderAnswers(scene, mesh, cam, 64, 48, 1);
    const auto two = RenderAnswers(scene, mesh, cam, 64, 48, 2);
    int hits = 0, differ = 0;
    for (std::size_t i = 0; i < one.size(); ++i) {
        hits += one[i].hit;
        if (one[i].hit != two[i].hit || one[i].instance != two[i].instance ||
            one[i].h.t != two[i].h.t || one[i].h.uv != two[i].h.uv)
            ++differ;
    }
    CHECK(hits > 300);
    CHECK(differ == 0);
    // Straight down the sphere's pole (a fan of triangles, two of them degenerate) and the lid.
    MethodCounters c;
    const NurbsInstance& sphere = scene.instances.back();
    for (double e : {0.0, 1e-12, 1e-6}) {
        NurbsHit h;
        REQUIRE(mesh.Intersect(sphere, WorldRay{{e, 6, e}, {0, -1, 0}}, 1e-9, HUGE_VAL, &h, c));
        INFO("t " << h.t << " uv " << h.uv.x << " " << h.uv.y);
        // The pole is a mesh vertex; the fan around it is within the chordal error there.
        CHECK(std::abs(h.t - (6 - 3.2 - 0.6)) < 1e-6);
        const glm::dvec3 p = glm::dvec3(sphere.objectFromWorld * glm::dvec4(0, 3.8, 0, 1));
        CHECK(glm::length(sphere.surface->Evaluate(h.uv.x, h.uv.y) - p) < 1e-3);
    }
    NurbsHit h;
    CHECK_FALSE(mesh.Intersect(sphere, WorldRay{{0, 6, 0}, {0, 0, 0}}, 1e-9, HUGE_VAL, &h, c));
    CHECK_FALSE(mesh.Intersect(sphere, WorldRay{{0, 6, 0}, {NAN, -1, 0}}, 1e-9, HUGE_VAL, &h, c));
    mesh.FlushCounters(c);
    CHECK(c["mesh.rays"] == 5u);
}
