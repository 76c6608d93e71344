// The seed-map method against clip at a tight tolerance, on images of exact and random surfaces.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;

namespace {

struct Scene {
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    void Add(nurbs::Surface s) { surfaces.push_back(std::move(s)); }
    void Place(int surface, const glm::dmat4& worldFromObject) {
        NurbsInstance in;
        in.surface = &surfaces[surface];
        in.worldFromObject = worldFromObject;
        in.objectFromWorld = glm::inverse(worldFromObject);
        in.instanceIndex = int(instances.size());
        in.objectIndex = int(instances.size());
        instances.push_back(in);
    }
};

glm::dmat4 Translate(glm::dvec3 t, double s = 1.0) {
    glm::dmat4 m(s);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

scene::Camera LookAt(glm::dvec3 from, glm::dvec3 at, double angleScale = 1.0) {
    scene::Camera c;
    c.location = from;
    c.direction = glm::normalize(at - from);
    // POV-Ray's left-handed frame: right = up x direction (y up, z into the screen).
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), c.direction));
    c.right = 1.33 * angleScale * right;
    c.up = angleScale * glm::normalize(glm::cross(c.direction, right));
    return c;
}

struct Reference {
    bool hit = false;
    int instance = -1;
    NurbsHit h;
};

Reference ClipNearest(const ClipMethod& clip, const std::vector<NurbsInstance>& instances,
                      const WorldRay& ray) {
    Reference r;
    double best = HUGE_VAL;
    MethodCounters c;
    for (const NurbsInstance& in : instances) {
        NurbsHit h;
        if (clip.Intersect(in, ray, 1e-9, best, &h, c)) {
            best = h.t;
            r.hit = true;
            r.instance = in.instanceIndex;
            r.h = h;
        }
    }
    return r;
}

struct Comparison {
    int hits = 0, silhouette = 0, disagreeAway = 0, disagreeSilhouette = 0, pointBad = 0,
        pointBadAway = 0;
    double worstAway = 0;
};

Comparison CompareImage(Scene& scene, const scene::Camera& camera, int W, int H,
                        MethodCounters* counters, double subpixelX = 0.5, double subpixelY = 0.5) {
    SeedMapMethod seed;
    seed.Build(scene.instances);
    seed.BuildForCamera(camera, W, H);
    INFO(seed.Warning());
    REQUIRE(seed.BuildStats().haveMap);
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    ClipMethod ref(tight);
    ref.Build(scene.instances);
    const CameraProjection proj(camera);
    nurbs::Bounds3 all;
    for (const auto& in : scene.instances) {
        const nurbs::Bounds3 b = ref.Pieces(in.surface)->Bounds();
        for (int c = 0; c < 8; ++c)
            all.Extend(glm::dvec3(in.worldFromObject * glm::dvec4((c & 1) ? b.hi.x : b.lo.x,
                                                                  (c & 2) ? b.hi.y : b.lo.y,
                                                                  (c & 4) ? b.hi.z : b.lo.z, 1.0)));
    }
    const double diag = glm::length(all.Diagonal());
    std::vector<Reference> refs(std::size_t(W) * H);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            refs[x + y * W] = ClipNearest(ref, scene.instances,
                                          proj.RayThrough(x + subpixelX, y + subpixelY, W, H));
    Comparison out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Reference& r = refs[x + y * W];
            bool sil = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
                    const Reference& n = refs[qx + qy * W];
                    if (n.hit != r.hit || n.instance != r.instance) sil = true;
                    // Self-occlusion (a fold, the torus' inner rim) is a silhouette too.
                    if (n.hit && r.hit && std::abs(n.h.t - r.h.t) > 0.02 * r.h.t) sil = true;
                }
            const WorldRay ray = proj.RayThrough(x + subpixelX, y + subpixelY, W, H);
            NurbsHit h;
            int inst = -1;
            const bool got = seed.IntersectCamera(x + subpixelX, y + subpixelY, ray, 1e-9, HUGE_VAL,
                                                  &inst, &h, *counters);
            if (sil) ++out.silhouette;
            if (got != r.hit || (got && inst != r.instance)) {
                (sil ? out.disagreeSilhouette : out.disagreeAway) += 1;
                continue;
            }
            if (!got) continue;
            ++out.hits;
            const glm::dvec3 p = ray.origin + h.t * ray.direction;
            const glm::dvec3 pr = ray.origin + r.h.t * ray.direction;
            const NurbsInstance& in = scene.instances[inst];
            const glm::dvec3 fromUv = glm::dvec3(
                in.worldFromObject * glm::dvec4(in.surface->Evaluate(h.uv.x, h.uv.y), 1));
            const double err = std::max(glm::length(p - pr), glm::length(p - fromUv));
            if (err > 1e-6 * diag) {
                ++out.pointBad;
                if (!sil) ++out.pointBadAway;
                if (std::getenv("NSC_DEBUG_SEEDMAP"))
                    WARN("bad " << x << "," << y << " inst " << inst << " t " << h.t << " ref "
                                << r.h.t << " uv " << h.uv.x << "," << h.uv.y << " refuv "
                                << r.h.uv.x << "," << r.h.uv.y << " method " << int(h.method)
                                << " it " << h.iterations << " sil " << sil);
            }
            if (!sil) out.worstAway = std::max(out.worstAway, err / diag);
        }
    return out;
}

}  // namespace

TEST_CASE("seedmap agrees with clip on an image of exact and random surfaces",
          "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Add(nurbs::MakeTorus(1.2, 0.35));
    std::mt19937_64 rng(23);
    scene.Add(nurbs::testing::RandomSurface(rng, 4, 4, 7, 6, true, 0.5, 2.0));
    scene.Place(0, Translate({0, 0, 0}));
    scene.Place(1, Translate({2.2, -0.3, 1.0}));
    scene.Place(2, Translate({-2.4, 0.2, 1.5}, 1.2));
    scene.Place(0, Translate({0.8, 0.9, -0.4}, 0.4));  // a small sphere in front, overlapping
    MethodCounters counters;
    const scene::Camera camera = LookAt({0.5, 2.0, -7.0}, {0, 0, 0.5});
    for (int pass = 0; pass < 2; ++pass) {
        // Pass 1: samples off the pixel centres (multiple samples per pixel).
        const double sx = pass == 0 ? 0.5 : 0.13, sy = pass == 0 ? 0.5 : 0.81;
        const Comparison c = CompareImage(scene, camera, 160, 120, &counters, sx, sy);
        INFO("pass " << pass << " hits " << c.hits << " silhouette pixels " << c.silhouette
                     << " disagreements away " << c.disagreeAway << " at silhouettes "
                     << c.disagreeSilhouette << " bad points " << c.pointBad << " worst "
                     << c.worstAway);
        CHECK(c.hits > 1500);
        CHECK(c.disagreeAway == 0);
        CHECK(c.disagreeSilhouette <= c.silhouette / 10);
        // Wrong roots only at (self-)silhouettes of the folded random surface, and rare there.
        CHECK(c.pointBadAway == 0);
        CHECK(c.pointBad <= c.hits / 200);
        CHECK(c.worstAway < 1e-6);
    }
    INFO("seeds " << counters["seedmap.seeds"] << " iterations " << counters["seedmap.iterations"]
                  << " handovers " << counters["seedmap.handovers"] << " fallbacks "
                  << counters["seedmap.fallbacks"] << " failures " << counters["seedmap.failures"]);
    CHECK(counters["seedmap.seeds"] > 3000);
    CHECK(counters["seedmap.handovers"] > 0);
    CHECK(counters["seedmap.iterations"] < 6 * counters["seedmap.seeds"]);
    // Fallbacks happen at silhouettes (rays just outside the tessellated outline); few elsewhere.
    CHECK(counters["seedmap.fallbacks"] < counters["seedmap.seeds"] / 3);
}

TEST_CASE("seedmap: the map holds only the pixels its visible boxes project to",
          "[methods][seedmap]") {
    // Outside the held rectangle no pixel may show a surface, and the rectangle keeps a margin
    // of background for the 3x3 neighbourhood: a pixel outside then reads as the whole map has it.
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, Translate({1.5, 0.8, 0}, 0.5));
    SeedMapMethod seed;
    seed.Build(scene.instances);
    const int W = 160, H = 120;
    seed.BuildForCamera(LookAt({0, 0, -8}, {0, 0, 0}), W, H);
    REQUIRE(seed.BuildStats().haveMap);
    const SeedMap& map = seed.Map();
    const PixelRect& r = map.rect;
    INFO("held " << r.x0 << "," << r.y0 << " - " << r.x1 << "," << r.y1);
    CHECK(seed.BuildStats().heldPixels == std::size_t(r.Width()) * r.Height());
    CHECK(seed.BuildStats().heldPixels < std::size_t(W) * H / 4);
    int drawn = 0, nearEdge = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            if (map.Id(x, y) == 0) continue;
            ++drawn;
            const bool edgeX = (r.x0 > 0 && x < r.x0 + 2) || (r.x1 < W && x >= r.x1 - 2);
            const bool edgeY = (r.y0 > 0 && y < r.y0 + 2) || (r.y1 < H && y >= r.y1 - 2);
            if (edgeX || edgeY) ++nearEdge;
        }
    CHECK(drawn > 100);
    CHECK(nearEdge == 0);
    // Camera rays outside it are misses, inside they hit as before.
    MethodCounters c;
    NurbsHit hit;
    int inst = -1;
    const CameraProjection proj(LookAt({0, 0, -8}, {0, 0, 0}));
    CHECK_FALSE(seed.IntersectCamera(5.5, 5.5, proj.RayThrough(5.5, 5.5, W, H), 0, HUGE_VAL, &inst,
                                     &hit, c));
    const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
    CHECK(seed.IntersectCamera(cx, cy, proj.RayThrough(cx, cy, W, H), 0, HUGE_VAL, &inst, &hit, c));

    // A box reaching behind the camera has no screen box: the map holds the whole image.
    SeedMapMethod inside;
    Scene around;
    around.Add(nurbs::MakeSphere(3.0));
    around.Place(0, Translate({0, 0, 0}));
    inside.Build(around.instances);
    inside.BuildForCamera(LookAt({0, 0, -2}, {0, 0, 1}), W, H);
    REQUIRE(inside.BuildStats().haveMap);
    CHECK(inside.BuildStats().heldPixels == std::size_t(W) * H);
}

TEST_CASE("seedmap: a held rectangle at the image's edge, orthographic, answers as clip does",
          "[methods][seedmap]") {
    // A sphere cut by the image's right edge, seen by an orthographic camera: the rectangle is
    // clamped there, and every pixel's camera ray, held or not, gets clip's nearest root.
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, Translate({2.3, -0.4, 0}, 0.6));
    scene::Camera cam = LookAt({0, 0, -8}, {0, 0, 0});
    cam.kind = scene::Camera::Kind::Orthographic;
    cam.right = {5.32, 0, 0};
    cam.up = {0, 4.0, 0};
    SeedMapMethod seed;
    seed.Build(scene.instances);
    const int W = 120, H = 90;
    seed.BuildForCamera(cam, W, H);
    REQUIRE(seed.BuildStats().haveMap);
    const PixelRect& r = seed.Map().rect;
    INFO("held " << r.x0 << "," << r.y0 << " - " << r.x1 << "," << r.y1);
    CHECK(r.x1 == W);  // clamped at the right edge
    CHECK(r.x0 > W / 2);
    CHECK(seed.BuildStats().heldPixels < std::size_t(W) * H / 3);
    ClipMethod clip;
    clip.Build(scene.instances);
    const CameraProjection proj(cam);
    MethodCounters c;
    int hits = 0, disagree = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const WorldRay ray = proj.RayThrough(px, py, W, H);
            const Reference ref = ClipNearest(clip, scene.instances, ray);
            NurbsHit h;
            int inst = -1;
            const bool got = seed.IntersectCamera(px, py, ray, 0, HUGE_VAL, &inst, &h, c);
            hits += got;
            if (got != ref.hit || (got && std::abs(h.t - ref.h.t) > 1e-7 * (1 + ref.h.t)))
                ++disagree;
        }
    INFO("hits " << hits);
    CHECK(hits > 300);
    CHECK(disagree == 0);
}

TEST_CASE("seedmap: the teapot's patch borders and collapsed lid", "[methods][seedmap]") {
    Scene scene;
    for (auto& s : nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teapot.txt")))
        scene.Add(std::move(s));
    // Newell's teapot is z-up: rotate to y-up.
    glm::dmat4 m(1.0);
    m[1] = glm::dvec4(0, 0, 1, 0);
    m[2] = glm::dvec4(0, 1, 0, 0);
    for (int i = 0; i < int(scene.surfaces.size()); ++i) scene.Place(i, m);
    MethodCounters counters;
    const Comparison c =
        CompareImage(scene, LookAt({1.5, 5.0, -7.0}, {0, 1.2, 0}, 0.8), 128, 96, &counters);
    INFO("hits " << c.hits << " silhouette pixels " << c.silhouette << " disagreements away "
                 << c.disagreeAway << " at silhouettes " << c.disagreeSilhouette << " bad points "
                 << c.pointBad << " worst " << c.worstAway << " fallbacks "
                 << counters["seedmap.fallbacks"] << " perturbations "
                 << counters["seedmap.perturbations"]);
    CHECK(c.hits > 2000);
    CHECK(c.disagreeAway == 0);
    CHECK(c.pointBadAway == 0);
    CHECK(c.pointBad <= c.hits / 1000);
}

TEST_CASE("seedmap: looking down a sphere's pole", "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, glm::dmat4(1.0));
    scene::Camera cam;
    cam.location = {0, 4, 0};
    cam.direction = {0, -1, 0};
    cam.right = {0.5, 0, 0};
    cam.up = {0, 0, 0.5};
    SeedMapMethod seed;
    seed.Build(scene.instances);
    seed.BuildForCamera(cam, 33, 33);
    REQUIRE(seed.BuildStats().haveMap);
    const CameraProjection proj(cam);
    MethodCounters c;
    for (double d : {0.0, 1e-9, 1e-5, 0.01}) {
        const double x = 16.5 + d, y = 16.5 - d;
        NurbsHit hit;
        int inst = -1;
        REQUIRE(seed.IntersectCamera(x, y, proj.RayThrough(x, y, 33, 33), 1e-9, HUGE_VAL, &inst,
                                     &hit, c));
        const WorldRay ray = proj.RayThrough(x, y, 33, 33);
        const glm::dvec3 p = ray.origin + hit.t * ray.direction;
        CHECK(std::abs(glm::length(p) - 1.0) < 1e-9);
        CHECK(inst == 0);
    }
}

TEST_CASE("seedmap: folded patch seen twice along a ray gives the nearest root",
          "[methods][seedmap]") {
    std::vector<glm::dvec4> pts;
    const glm::dvec2 profile[4] = {{0, 1}, {3, -1.5}, {-3, -1.5}, {0.5, 1}};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) pts.emplace_back(profile[i].x, double(j), profile[i].y, 1.0);
    Scene scene;
    scene.Add(nurbs::Surface(4, 2, 4, 2, {}, {}, pts));
    scene.Place(0, glm::dmat4(1.0));
    MethodCounters counters;
    for (double side : {-1.0, 1.0}) {
        const Comparison c =
            CompareImage(scene, LookAt({6.0 * side, 0.5, -0.3}, {0, 0.5, -0.3}), 64, 48, &counters);
        INFO("side " << side << " hits " << c.hits << " away " << c.disagreeAway);
        CHECK(c.hits > 100);
        CHECK(c.disagreeAway == 0);
        CHECK(c.pointBad == 0);
    }
}

TEST_CASE(
    "seedmap: spheres of 0.1-1.5 pixels and a thin tube are neither missed nor seen from behind",
    "[methods][seedmap]") {
    // The rasteriser can miss a sphere between its pixel samples, and on objects of about a
    // pixel the far side lies within any depth allowance: the map marks such instances and
    // clip answers for them (stability suite, subpixel_slivers).
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Add(nurbs::MakeTorus(1.0, 0.02));  // tube 0.3 pixel thick at this distance
    const int W = 96, H = 72;
    const double pixel = 1.33 * 10.0 / W;  // footprint at depth 10
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (int i = 0; i < 40; ++i) {
        const double radius = (0.1 + 1.4 * (i % 8) / 7.0) * pixel;
        scene.Place(0, Translate({5.5 * uni(rng), 4.0 * uni(rng), 0.5 * uni(rng)}, radius));
    }
    glm::dmat4 tube = Translate({0.3, -0.2, 0.0}, 3.0);
    tube[1] = glm::dvec4(0, 0, 3.0, 0), tube[2] = glm::dvec4(0, 3.0, 0, 0);  // face the camera
    scene.Place(1, tube);
    MethodCounters counters;
    const Comparison c = CompareImage(scene, LookAt({0, 0, -10}, {0, 0, 0}), W, H, &counters);
    INFO("hits " << c.hits << " silhouette pixels " << c.silhouette << " disagreements away "
                 << c.disagreeAway << " at silhouettes " << c.disagreeSilhouette << " bad points "
                 << c.pointBad << " checks " << counters["seedmap.checks"]);
    CHECK(c.hits > 60);
    CHECK(c.disagreeAway == 0);
    CHECK(c.disagreeSilhouette == 0);
    CHECK(c.pointBad == 0);
    CHECK(counters["seedmap.checks"] > 0);
}

TEST_CASE("seedmap: nothing in view needs no OpenGL; secondary rays go to clip",
          "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, glm::dmat4(1.0));
    SeedMapMethod seed;
    seed.Build(scene.instances);
    scene::Camera away;
    away.location = {0, 0, 5};
    away.direction = {0, 0, 1};  // looking away from the sphere
    seed.BuildForCamera(away, 20, 20);
    CHECK(seed.BuildStats().haveMap);
    CHECK(seed.BuildStats().instancesInView == 0);
    CHECK(seed.BuildStats().triangles == 0);
    MethodCounters c;
    NurbsHit hit;
    int inst = -1;
    const CameraProjection proj(away);
    CHECK_FALSE(
        seed.IntersectCamera(10, 10, proj.RayThrough(10, 10, 20, 20), 0, HUGE_VAL, &inst, &hit, c));
    REQUIRE(seed.Intersect(scene.instances[0], {{0, 0, -5}, {0, 0, 1}}, 1e-9, HUGE_VAL, &hit, c));
    CHECK(hit.t == Approx(4.0).epsilon(1e-12));
    CHECK(hit.method == IdOf(scene::NurbsMethod::Clip));
}

TEST_CASE("seedmap: results do not depend on thread count", "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeTorus(1.0, 0.4));
    scene.Place(0, glm::dmat4(1.0));
    const scene::Camera cam = LookAt({0.3, 2.5, -4.0}, {0, 0, 0});
    SeedMapMethod seed;
    seed.Build(scene.instances);
    seed.BuildForCamera(cam, 96, 72);
    REQUIRE(seed.BuildStats().haveMap);
    const CameraProjection proj(cam);
    auto run = [&](int threads) {
        std::vector<double> t(96 * 72, -1.0);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
        for (int y = 0; y < 72; ++y) {
            MethodCounters c;
            for (int x = 0; x < 96; ++x) {
                NurbsHit h;
                int inst = -1;
                if (seed.IntersectCamera(x + 0.5, y + 0.5,
                                         proj.RayThrough(x + 0.5, y + 0.5, 96, 72), 1e-9, HUGE_VAL,
                                         &inst, &h, c))
                    t[x + y * 96] = h.t;
            }
        }
        return t;
    };
    const auto one = run(1), two = run(2);
    CHECK(one == two);
    CHECK(std::count_if(one.begin(), one.end(), [](double v) { return v > 0; }) > 500);
}

TEST_CASE("seedmap: an image beyond OpenGL's limits falls back to clip", "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, glm::dmat4(1.0));
    scene::Camera cam;
    cam.location = {0, 0, -5};
    cam.right = {1.33 * 400, 0, 0};  // a very wide, 1-pixel-high strip through the sphere
    cam.up = {0, 1.0 / 50, 0};
    SeedMapMethod seed;
    seed.Build(scene.instances);
    seed.BuildForCamera(cam, 20000, 1);
    CHECK_FALSE(seed.BuildStats().haveMap);
    CHECK_FALSE(seed.Warning().empty());
    const CameraProjection proj(cam);
    MethodCounters c;
    NurbsHit hit;
    int inst = -1;
    REQUIRE(seed.IntersectCamera(10000.0, 0.5, proj.RayThrough(10000.0, 0.5, 20000, 1), 1e-9,
                                 HUGE_VAL, &inst, &hit, c));
    CHECK(hit.method == kSeedMapFellBackToClip);
    CHECK(hit.t == Approx(4.0).margin(1e-3));
    CHECK(c["seedmap.nomap"] == 1);
    // Pixel coordinates outside the image or not finite never crash.
    seed.BuildForCamera(cam, 64, 1);
    REQUIRE(seed.BuildStats().haveMap);
    CHECK_NOTHROW(seed.IntersectCamera(std::nan(""), -1e300, proj.RayThrough(0, 0, 64, 1), 1e-9,
                                       HUGE_VAL, &inst, &hit, c));
}

TEST_CASE("seedmap: a surface behind the caller's nearer hit needs no fallback",
          "[methods][seedmap]") {
    Scene scene;
    scene.Add(nurbs::MakeSphere(1.0));
    scene.Place(0, glm::dmat4(1.0));
    const scene::Camera cam = LookAt({0, 0, -5}, {0, 0, 0});
    SeedMapMethod seed;
    seed.Build(scene.instances);
    seed.BuildForCamera(cam, 64, 48);
    REQUIRE(seed.BuildStats().haveMap);
    const CameraProjection proj(cam);
    MethodCounters c;
    int hits = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            NurbsHit h;
            int inst = -1;
            const WorldRay ray = proj.RayThrough(x + 0.5, y + 0.5, 64, 48);
            // An occluder at t = 3 (in front of the sphere at t >= 4).
            CHECK_FALSE(seed.IntersectCamera(x + 0.5, y + 0.5, ray, 1e-9, 3.0, &inst, &h, c));
            if (seed.IntersectCamera(x + 0.5, y + 0.5, ray, 1e-9, HUGE_VAL, &inst, &h, c)) ++hits;
        }
    CHECK(hits > 200);
    std::string all;
    for (auto& [k, v] : c) all += k + "=" + std::to_string(v) + " ";
    INFO(all);
    CHECK(c["seedmap.seeds"] > 200);
    CHECK(c["seedmap.fallbacks"] < 20);
}
