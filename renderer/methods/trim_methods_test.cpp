// Trimmed surfaces in clip, martin and mesh: a root in a hole is no hit and the search goes on
// (to a farther root of the same surface, to a surface behind).
#include <catch2/catch.hpp>

#include "renderer/methods/martin_method.h"
#include "renderer/methods/mesh_method.h"
#include "renderer/methods/trim_test_support.h"

using namespace nsc;
using namespace nsc::render;
using namespace nsc::render::testing;

TEST_CASE("trimmed surfaces: clip sees through holes exactly", "[methods][trim]") {
    TrimScene t;
    Build(&t);
    const scene::Camera cam = LookAt({0.3, 0.2, -6}, {0.4, 0, 0.5});
    const int W = 80, H = 60;
    const Image im = ReferenceImage(t, cam, W, H);
    ClipMethod clip;
    clip.Build(t.scene.instances);
    const Tally c = Compare(im, ByInstance(t, clip));
    INFO("clip compared " << c.compared << " wrong " << c.wrong << " through holes "
                          << c.throughHoles);
    CHECK(c.compared > W * H / 2);
    CHECK(c.throughHoles > 100);
    CHECK(c.wrong == 0);
    const Tally s2 = Compare(im, ByInstance(t, clip, true));
    CHECK(s2.wrong == 0);
}

TEST_CASE("trimmed surfaces: martin and mesh honour the trim", "[methods][trim]") {
    TrimScene t;
    Build(&t);
    const scene::Camera cam = LookAt({0.3, 0.2, -6}, {0.4, 0, 0.5});
    const int W = 48, H = 36;
    const Image im = ReferenceImage(t, cam, W, H);
    MartinMethod martin;
    martin.Build(t.scene.instances);
    const Tally m = Compare(im, ByInstance(t, martin));
    INFO("martin compared " << m.compared << " wrong " << m.wrong);
    // Martin's Newton may miss a root (no hole-specific failure): a few per cent at most.
    CHECK(m.wrong <= m.compared / 50);
    MeshOptions mo;
    mo.segmentsPerSpan = 64;
    MeshMethod mesh(mo);
    mesh.Build(t.scene.instances);
    // The mesh's roots are approximate (its (u, v) interpolated, its depth off by the chord):
    // which surface it hits is compared, away from trim edges by more than its error.
    const Tally me = Compare(im, ByInstance(t, mesh), 1e-2);
    INFO("mesh compared " << me.compared << " wrong (depth included) " << me.wrong);
    CHECK(me.wrong <= me.compared / 50);
    ClipMethod clip;
    clip.Build(t.scene.instances);
    // Through a hole of the plate a mesh sees the wall behind, never the plate.
    MethodCounters c;
    const NurbsInstance& front = t.scene.instances[0];
    const WorldRay through{{-0.1, 0, -5}, {0, 0, 1}};  // (u, v) = (0.45, 0.5): the hole's centre
    NurbsHit h;
    CHECK_FALSE(mesh.Intersect(front, through, 1e-9, HUGE_VAL, &h, c));
    CHECK_FALSE(martin.Intersect(front, through, 1e-9, HUGE_VAL, &h, c));
    CHECK_FALSE(clip.Intersect(front, through, 1e-9, HUGE_VAL, &h, c));
    // Shadow rays (any hit): the first root of a piece may be the one in the hole.
    CHECK_FALSE(clip.IntersectSecondary(front, through, 1e-9, HUGE_VAL, nullptr, true, &h, c));
    const NurbsInstance& wall = t.scene.instances[2];
    CHECK(clip.IntersectSecondary(wall, through, 1e-9, HUGE_VAL, nullptr, true, &h, c));
    const WorldRay solid{{-0.8, 0.8, -5}, {0, 0, 1}};
    CHECK(clip.IntersectSecondary(front, solid, 1e-9, HUGE_VAL, nullptr, true, &h, c));
    CHECK(mesh.Intersect(front, solid, 1e-9, HUGE_VAL, &h, c));
    CHECK(martin.Intersect(front, solid, 1e-9, HUGE_VAL, &h, c));
}

TEST_CASE("trimmed surfaces: no ray passes between two faces that share a trim edge",
          "[methods][trim]") {
    TrimScene t;
    BuildSeams(&t);
    const Image im = ReferenceImage(t, LookAt({0.3, 0.2, -6}, {0.4, 0, 0.5}), 120, 90);
    ClipMethod clip;
    clip.Build(t.scene.instances);
    CHECK(Leaks(im, ByInstance(t, clip)) == 0);
    CHECK(Leaks(im, ByInstance(t, clip, true)) == 0);
    // Rays exactly at points of the seam (the circle's start, its extremes in u and v, a
    // point between): the even-odd rule's half-open spans give each to one of the two faces.
    const double c = 0.3 * std::sqrt(0.5);
    for (glm::dvec2 uv :
         {glm::dvec2(0.75, 0.5), glm::dvec2(0.15, 0.5), glm::dvec2(0.45, 0.8),
          glm::dvec2(0.45, 0.2), glm::dvec2(0.45 + c, 0.5 + c), glm::dvec2(0.45 - c, 0.5 - c)}) {
        const WorldRay ray{{2 * uv.x - 1, 2 * uv.y - 1, -5}, {0, 0, 1}};
        INFO("seam point " << uv.x << ", " << uv.y);
        int owners = 0;
        MethodCounters counters;
        for (int k = 0; k < 2; ++k) {
            NurbsHit h;
            owners += clip.Intersect(t.scene.instances[std::size_t(k)], ray, 1e-9, HUGE_VAL, &h,
                                     counters);
        }
        CHECK(owners >= 1);
    }
}
