// The seed map's work follows the pixels: what cannot reach the image is not tessellated, and
// an instance of a few pixels gets the fewest triangles; the answers stay clip's.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "renderer/methods/method_test_support.h"
#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/primitives.h"

using namespace nsc;
using namespace nsc::render;

namespace {

struct Scene {
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    void Place(const nurbs::Surface* s, const glm::dmat4& worldFromObject) {
        instances.push_back(testing::Instance(*s, int(instances.size()), worldFromObject));
        instances.back().objectIndex = instances.back().instanceIndex;
    }
};

glm::dmat4 Translate(glm::dvec3 t, double s = 1.0) {
    glm::dmat4 m(s);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

// Looking along +z from `from` (POV-Ray's left-handed frame: x right, y up).
scene::Camera Ahead(glm::dvec3 from) {
    scene::Camera c;
    c.location = from;
    c.direction = {0, 0, 1};
    c.right = {1.33, 0, 0};
    c.up = {0, 1, 0};
    return c;
}

// A bicubic B-spline height field over [-size, size]^2 in x and z at height y, n x n spans,
// gently waved so that no two spans are alike.
nurbs::Surface Floor(double size, double y, int n) {
    const int count = n + 3;
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < count; ++j)
        for (int i = 0; i < count; ++i) {
            const double x = -size + 2 * size * i / (count - 1),
                         z = -size + 2 * size * j / (count - 1);
            pts.push_back({x, y + 0.1 * std::sin(1.3 * i + 0.7 * j), z, 1.0});
        }
    return nurbs::Surface(4, 4, count, count, {}, {}, pts);
}

// A bicubic bump over [-1, 1]^2 in x and y, its middle raised towards -z.
nurbs::Surface Bump() {
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
            pts.push_back({-1 + 2.0 * i / 3, -1 + 2.0 * j / 3, inner ? -0.6 : 0.0, 1.0});
        }
    return nurbs::Surface(4, 4, 4, 4, {}, {}, pts);
}

// Clip's nearest hit over all instances.
bool ClipNearest(const ClipMethod& clip, const std::vector<NurbsInstance>& instances,
                 const WorldRay& ray, int* instance, NurbsHit* hit) {
    double best = HUGE_VAL;
    bool found = false;
    MethodCounters c;
    for (const NurbsInstance& in : instances) {
        NurbsHit h;
        if (clip.Intersect(in, ray, 1e-9, best, &h, c)) {
            best = h.t, *hit = h, *instance = in.instanceIndex, found = true;
        }
    }
    return found;
}

// Every pixel's camera ray: the same instance as clip's nearest, at the same point.
void AgreesWithClip(SeedMapMethod& seed, const Scene& scene, const scene::Camera& camera, int W,
                    int H) {
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    ClipMethod ref(tight);
    ref.Build(scene.instances);
    const CameraProjection proj(camera);
    MethodCounters c;
    int disagree = 0, hits = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const WorldRay ray = proj.RayThrough(x + 0.5, y + 0.5, W, H);
            NurbsHit a, b;
            int ia = -1, ib = -1;
            const bool ga = seed.IntersectCamera(x + 0.5, y + 0.5, ray, 1e-9, HUGE_VAL, &ia, &a, c);
            const bool gb = ClipNearest(ref, scene.instances, ray, &ib, &b);
            if (ga != gb || (ga && (ia != ib || std::abs(a.t - b.t) > 1e-6 * (1 + b.t))))
                ++disagree;
            hits += ga ? 1 : 0;
        }
    CHECK(hits > 0);
    CHECK(disagree == 0);
}

}  // namespace

TEST_CASE("seedmap: instances behind the camera or beside the view are not tessellated",
          "[methods][seedmap]") {
    Scene scene;
    scene.surfaces.push_back(nurbs::MakeSphere(1.0));
    const nurbs::Surface* sphere = &scene.surfaces[0];
    scene.Place(sphere, Translate({0, 0, 6}));    // in view
    scene.Place(sphere, Translate({0, 0, -6}));   // behind the camera
    scene.Place(sphere, Translate({40, 0, 6}));   // far right of the view
    scene.Place(sphere, Translate({0, -30, 2}));  // below it
    Scene alone;
    alone.Place(sphere, Translate({0, 0, 6}));
    const scene::Camera camera = Ahead({0, 0, 0});
    SeedMapMethod all, one;
    all.Build(scene.instances);
    one.Build(alone.instances);
    all.BuildForCamera(camera, 80, 60);
    one.BuildForCamera(camera, 80, 60);
    REQUIRE(all.BuildStats().haveMap);
    CHECK(all.BuildStats().instancesInView == 1);
    CHECK(all.BuildStats().triangles == one.BuildStats().triangles);
    CHECK(all.BuildStats().vertices == one.BuildStats().vertices);
    AgreesWithClip(all, scene, camera, 80, 60);
}

TEST_CASE("seedmap: spans of a surface that leave the view are not tessellated, same map",
          "[methods][seedmap]") {
    // A floor of 24 x 24 spans under the camera, reaching behind it and far beyond both sides
    // of the view: only the spans that can reach the image are drawn, and the map is the one
    // the whole surface gives, bit for bit.
    Scene scene;
    scene.surfaces.push_back(Floor(60.0, -1.0, 24));
    scene.Place(&scene.surfaces[0], glm::dmat4(1.0));
    const scene::Camera camera = Ahead({0, 0, 0});
    const int W = 96, H = 72;
    SeedMapOptions whole;
    whole.cullSpans = false;
    SeedMapMethod culled, full(whole);
    culled.Build(scene.instances);
    full.Build(scene.instances);
    culled.BuildForCamera(camera, W, H);
    full.BuildForCamera(camera, W, H);
    REQUIRE(culled.BuildStats().haveMap);
    REQUIRE(full.BuildStats().haveMap);
    INFO("triangles " << culled.BuildStats().triangles << " of " << full.BuildStats().triangles);
    CHECK(full.BuildStats().culledSpans == 0);
    // Behind the camera are half the spans, and most of the rest are beside the view.
    CHECK(culled.BuildStats().culledSpans > 24 * 24 / 2);
    CHECK(culled.BuildStats().culledSpans < 24 * 24);  // counted per span, not per grid cell
    CHECK(culled.BuildStats().triangles * 3 < full.BuildStats().triangles);
    CHECK(culled.BuildStats().vertices * 3 < full.BuildStats().vertices);
    const SeedMap &a = culled.Map(), &b = full.Map();
    REQUIRE(a.rect.x0 == b.rect.x0);
    REQUIRE(a.rect.y1 == b.rect.y1);
    CHECK(a.ids == b.ids);
    CHECK(a.params == b.params);
    std::size_t drawn = 0;
    for (std::uint32_t id : a.ids) drawn += id != 0 ? 1 : 0;
    CHECK(drawn > std::size_t(W) * H / 4);
    AgreesWithClip(culled, scene, camera, W, H);
}

TEST_CASE("seedmap: an instance of a few pixels gets one cell per span", "[methods][seedmap]") {
    // Bumps at distances where they cover about 40, 3 and 1 pixels across: the two small ones
    // are below coarsePixels (and tinyPixels, so clip answers in their boxes) and get two
    // triangles each; the large one keeps the density its size needs.
    Scene scene;
    scene.surfaces.push_back(Bump());
    const nurbs::Surface* bump = &scene.surfaces[0];
    scene.Place(bump, Translate({-1.5, 0, 4}));
    scene.Place(bump, Translate({12, 4, 60}));
    scene.Place(bump, Translate({-20, -10, 150}));
    const scene::Camera camera = Ahead({0, 0, 0});
    const int W = 80, H = 60;
    SeedMapOptions fine;
    fine.coarsePixels = 0;  // every instance as densely as its size needs
    SeedMapMethod coarse, dense(fine);
    coarse.Build(scene.instances);
    dense.Build(scene.instances);
    coarse.BuildForCamera(camera, W, H);
    dense.BuildForCamera(camera, W, H);
    REQUIRE(coarse.BuildStats().haveMap);
    CHECK(coarse.BuildStats().instancesInView == 3);
    CHECK(coarse.BuildStats().coarseInstances == 2);
    CHECK(dense.BuildStats().coarseInstances == 0);
    CHECK(coarse.BuildStats().checkedInstances == 2);
    // The large bump's triangles, then two per small one.
    SeedMapMethod large;
    Scene first;
    first.Place(bump, Translate({-1.5, 0, 4}));
    large.Build(first.instances);
    large.BuildForCamera(camera, W, H);
    CHECK(large.BuildStats().triangles > 8);
    CHECK(coarse.BuildStats().triangles == large.BuildStats().triangles + 2 * 2);
    CHECK(dense.BuildStats().triangles > coarse.BuildStats().triangles);
    AgreesWithClip(coarse, scene, camera, W, H);
    AgreesWithClip(dense, scene, camera, W, H);
}
