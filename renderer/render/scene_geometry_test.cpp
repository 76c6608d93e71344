// SceneGeometry: the camera coverage rectangle and the seed map built beside the tracing.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "renderer/cameras/camera.h"
#include "renderer/render/render.h"
#include "renderer/render/scene_geometry.h"

using namespace nsc;
using namespace nsc::render;

namespace {

// A curved bicubic patch over [x0, x0 + size]^2 (in x and y) at depth z, bulging towards the
// camera in the middle: its silhouette is not its control hull's.
scene::Object BumpPatch(double x0, double y0, double size, double z) {
    scene::NurbsPatch patch;
    patch.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    patch.knotsV = patch.knotsU;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const bool inner = i > 0 && i < 3 && j > 0 && j < 3;
            patch.points.push_back(
                {x0 + size * i / 3, y0 + size * j / 3, inner ? z - 0.4 * size : z, 1});
        }
    scene::Object o;
    o.shape = patch;
    o.texture.pigment.color1 = {0.8, 0.6, 0.2};
    return o;
}

scene::Description SceneWith(std::vector<scene::Object> objects) {
    scene::Description d;  // camera at the origin looking along +z
    scene::Light l;
    l.position = {2, 3, -4};
    d.lights.push_back(l);
    d.objects = std::move(objects);
    return d;
}

// Every pixel centre whose camera ray meets a top-level patch (found by the secondary method,
// exact clip, through the BVH) must lie inside the camera NURBS rectangle. Returns the number
// of pixel centres outside it.
int CheckRectangleHoldsHits(const scene::Description& d, int width, int height) {
    SceneGeometry g;
    std::map<std::string, std::uint64_t> counters;
    g.Build(d, scene::NurbsMethod::SeedMap, scene::NurbsMethod::Clip, width, height, counters);
    int outside = 0, hits = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            const math::Ray ray = GenerateCameraRay(d.camera, width, height, cx, cy);
            shapes::SurfaceHit h;
            const bool hit = g.Intersect(ray, 0.0, math::kInfinity, &h, false);
            if (g.OutsideCameraNurbs(cx, cy)) {
                ++outside;
                INFO("pixel " << x << ", " << y);
                CHECK_FALSE(hit);
                // ... and the camera method is never asked there, so it cannot disagree.
                shapes::SurfaceHit c;
                CHECK_FALSE(g.IntersectCameraNurbs(cx, cy, ray, 0.0, math::kInfinity, &c));
            }
            hits += hit;
            // A pixel the renderer may trace before the seed map exists: every sample position
            // in it, its far edges included, is outside, and no ray through one meets a patch.
            if (g.PixelOutsideCameraNurbs(x, y)) {
                for (const auto& [ox, oy] :
                     {std::pair{0.0, 0.0}, {1.0, 1.0}, {0.999, 0.001}, {0.25, 0.75}}) {
                    INFO("pixel " << x << ", " << y << " at offset " << ox << ", " << oy);
                    CHECK(g.OutsideCameraNurbs(x + ox, y + oy));
                    const math::Ray r = GenerateCameraRay(d.camera, width, height, x + ox, y + oy);
                    shapes::SurfaceHit h2;
                    CHECK_FALSE(g.Intersect(r, 0.0, math::kInfinity, &h2, false));
                }
            }
        }
    REQUIRE(hits > 0);  // the patch is in view: the check above was exercised
    return outside;
}

}  // namespace

TEST_CASE("camera NURBS rectangle holds every camera-ray hit on a top-level patch",
          "[render][nurbs]") {
    SECTION("a small patch off the centre leaves most of the image outside") {
        const auto d = SceneWith({BumpPatch(0.3, 0.1, 0.5, 3.0)});
        const int outside = CheckRectangleHoldsHits(d, 64, 48);
        CHECK(outside > 64 * 48 / 2);
    }
    SECTION("two patches on either side") {
        const auto d = SceneWith({BumpPatch(-1.2, -0.6, 0.4, 2.5), BumpPatch(0.6, 0.3, 0.4, 4.0)});
        CHECK(CheckRectangleHoldsHits(d, 80, 60) > 0);
        // Between them, inside the rectangle that holds both, but outside each patch's own
        // projected box: outside too (per-instance coverage, not one rectangle).
        SceneGeometry g;
        std::map<std::string, std::uint64_t> counters;
        g.Build(d, scene::NurbsMethod::SeedMap, scene::NurbsMethod::Clip, 80, 60, counters);
        CHECK(g.OutsideCameraNurbs(40.5, 30.5));
        CHECK(g.PixelOutsideCameraNurbs(40, 30));
        CHECK(g.RegionOutsideCameraNurbs(36, 26, 44, 34));
        CHECK_FALSE(g.RegionOutsideCameraNurbs(0, 0, 80, 60));
    }
    SECTION("a patch off the image: positions off the image where it projects are not outside") {
        // Off-image positions are looked up at the nearest edge pixel, which must then be
        // covered (review: a patch at x in [-20, -8] pixels was missed by the lookup at -10).
        const auto d = SceneWith({BumpPatch(-3.0, -0.2, 0.4, 3.0), BumpPatch(0.3, 0.1, 0.5, 3.0)});
        SceneGeometry g;
        std::map<std::string, std::uint64_t> counters;
        g.Build(d, scene::NurbsMethod::SeedMap, scene::NurbsMethod::Clip, 80, 60, counters);
        int hits = 0;
        for (double x = -400; x < 0; x += 0.5)
            for (double y = 0.5; y < 60; y += 1.0) {
                const math::Ray ray = GenerateCameraRay(d.camera, 80, 60, x, y);
                shapes::SurfaceHit h;
                if (!g.Intersect(ray, 0.0, math::kInfinity, &h, false)) continue;
                ++hits;
                INFO("position " << x << ", " << y);
                CHECK_FALSE(g.OutsideCameraNurbs(x, y));
                CHECK_FALSE(g.RegionOutsideCameraNurbs(x - 1, y - 1, x + 0.5, y + 0.5));
            }
        CHECK(hits > 0);
    }
    SECTION("a patch reaching behind the camera: no position is excluded") {
        const auto d = SceneWith({BumpPatch(-2, -2, 4, 3.0), BumpPatch(-0.2, -0.2, 0.4, 0.05)});
        CHECK(CheckRectangleHoldsHits(d, 40, 30) == 0);
    }
}

TEST_CASE("seed map built beside the tracing: images and counters as with one thread",
          "[render][nurbs][determinism]") {
    // The first patch is small, so most tiles are traced while the seed map is being built.
    auto d = SceneWith({BumpPatch(0.3, 0.1, 0.5, 3.0), BumpPatch(-0.9, -0.5, 0.3, 2.0)});
    scene::Object floor;
    floor.shape = scene::Plane{{0, 1, 0}, -1.0};
    d.objects.push_back(floor);
    Options o;
    o.width = 160, o.height = 120;
    o.cameraMethod = scene::NurbsMethod::SeedMap;
    o.secondaryMethod = scene::NurbsMethod::Clip;
    Stats s1, s2, s3;
    o.threads = 1;
    const Image a = Render(d, o, &s1);
    o.threads = 2;
    const Image b = Render(d, o, &s2);
    o.threads = 3;
    const Image c = Render(d, o, &s3);
    CHECK(a.rgba == b.rgba);
    CHECK(a.rgba == c.rgba);
    s1.counters.erase("render.threads"), s2.counters.erase("render.threads"),
        s3.counters.erase("render.threads");
    CHECK(s1.counters == s2.counters);
    CHECK(s1.counters == s3.counters);
    CHECK(s1.counters["render.tiles_outside_camera_nurbs"] > 0);
    // The seed map was built and answered rays (not clip standing in without OpenGL).
    CHECK(s1.counters["seedmap.seeds"] > 0);
    CHECK(s1.counters.count("seedmap.nomap") == 0);
    CHECK(s2.timings.count("render.overlapped_build") == 1);
    CHECK(s1.timings.count("render.overlapped_build") == 0);
}
