// Secondary rays leaving NURBS hits: through Render(), the start-root proof is used and the
// image does not depend on the thread count; through SceneGeometry, the start query changes
// no answer (Render() has no switch to leave it out, so the comparison is made a level down).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "renderer/cameras/camera.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"
#include "renderer/render/integrator.h"
#include "renderer/render/render.h"
#include "renderer/render/scene_geometry.h"

using namespace nsc;
using namespace nsc::render;

namespace {

// A kernel surface as a scene patch (Euclidean points with the weight in .w).
scene::NurbsPatch ToPatch(const nurbs::Surface& s) {
    scene::NurbsPatch p;
    p.orderU = s.OrderU(), p.orderV = s.OrderV();
    p.countU = s.CountU(), p.countV = s.CountV();
    p.knotsU = s.KnotsU(), p.knotsV = s.KnotsV();
    for (int j = 0; j < s.CountV(); ++j)
        for (int i = 0; i < s.CountU(); ++i)
            p.points.emplace_back(s.ControlPoint(i, j), s.Weight(i, j));
    p.uRange = s.URange(), p.vRange = s.VRange();
    return p;
}

// A reflective NURBS sphere and a bump patch (self-shadowing where it dips) over a floor.
scene::Description Scene() {
    scene::Description d;
    d.camera.location = {0, 0.5, -2.2};
    d.camera.direction = glm::normalize(glm::dvec3(0, -0.25, 1));
    d.camera.right = {1.33, 0, 0};
    d.camera.up = {0, 1, 0};
    scene::Light light;
    light.position = {3, 5, -3};
    d.lights.push_back(light);
    d.settings.background = {0.1, 0.2, 0.3};

    scene::Object floor;
    floor.shape = scene::Plane{{0, 1, 0}, -1};
    floor.texture.pigment.color1 = {0.9, 0.9, 0.9};
    d.objects.push_back(floor);

    scene::Object ball;
    ball.shape = ToPatch(nurbs::MakeSphere(0.7, {-0.8, -0.3, 0.5}));
    ball.texture.pigment.color1 = {0.8, 0.3, 0.2};
    ball.texture.finish.reflection = {0.3, 0.3, 0.3};
    ball.texture.finish.reflectionMin = ball.texture.finish.reflection;
    ball.texture.finish.phong = 0.6;
    d.objects.push_back(ball);

    // A bowl (the bump's inner points sunk), its far rim tilted up: reflection and shadow
    // rays leaving its inside can meet it again.
    scene::NurbsPatch bump = nurbs::testing::BumpPatch(0.0, -1.2);
    for (auto& q : bump.points)
        q = glm::dvec4(0.7 * q.x + 0.9, 0.9 * q.z + 0.25 * q.y - 0.1, 0.7 * q.y + 0.6, q.w);
    scene::Object patch;
    patch.shape = bump;
    patch.texture.pigment.color1 = {0.3, 0.7, 0.4};
    patch.texture.finish.reflection = {0.4, 0.4, 0.4};
    patch.texture.finish.reflectionMin = patch.texture.finish.reflection;
    d.objects.push_back(patch);
    return d;
}

}  // namespace

TEST_CASE("secondary rays from NURBS hits: the start root is proved, threads agree",
          "[render][secondary]") {
    Options o;
    o.width = 64, o.height = 48;
    o.cameraMethod = scene::NurbsMethod::Clip;
    o.secondaryMethod = scene::NurbsMethod::Clip;
    o.threads = 1;
    Stats one, two;
    const Image a = Render(Scene(), o, &one);
    o.threads = 2;
    const Image b = Render(Scene(), o, &two);
    REQUIRE(a.rgba.size() == std::size_t(64 * 48 * 4));
    REQUIRE(a.rgba == b.rgba);
    REQUIRE(one.counters["render.nurbs_instances"] == 2u);
    CHECK(one.shadowRays > 0);
    CHECK(one.reflectionRays > 0);
    CHECK(one.counters["clip.start_roots_proved"] > 0);
    CHECK(one.counters["clip.start_roots_proved"] == two.counters["clip.start_roots_proved"]);
    CHECK(one.counters["clip.steps"] == two.counters["clip.steps"]);
    // Most NURBS-leaving secondary rays start on a sphere or a gentle dip: the proof should
    // carry most of them (not checked per ray here; start_root_test.cpp does).
    INFO("proved " << one.counters["clip.start_roots_proved"] << " clip rays "
                   << one.counters["clip.rays"]);
    CHECK(one.counters["clip.start_roots_proved"] * 10 > one.counters["clip.rays"]);
}

namespace {

bool SameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

TEST_CASE("secondary rays from NURBS hits: the start query changes no answer",
          "[render][secondary]") {
    const scene::Description d = Scene();
    const int W = 64, H = 48;
    SceneGeometry g;
    std::map<std::string, std::uint64_t> buildCounters;
    g.Build(d, scene::NurbsMethod::Clip, scene::NurbsMethod::Clip, W, H, buildCounters);
    std::mt19937_64 rng(9);
    std::normal_distribution<double> normal(0, 1);
    int leaving = 0, rays = 0, hits = 0, sameNurbs = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const math::Ray camera = GenerateCameraRay(d.camera, W, H, x + 0.5, y + 0.5);
            shapes::SurfaceHit at;
            if (!g.Intersect(camera, 0.0, math::kInfinity, &at, false) || !at.primitive->IsNurbs())
                continue;
            ++leaving;
            const shapes::RayQuery start{at.primitive, at.uv, false};
            const glm::dvec3 dir = glm::normalize(camera.direction);
            const glm::dvec3 toLight = d.lights[0].position - at.p;
            glm::dvec3 random(normal(rng), normal(rng), normal(rng));
            // Shadow, mirror reflection, and a random direction (into the surface half the time).
            const glm::dvec3 dirs[3] = {glm::normalize(toLight),
                                        dir - 2 * glm::dot(dir, at.ng) * at.ng,
                                        glm::normalize(random)};
            for (int k = 0; k < 3; ++k) {
                const math::Ray ray{OffsetOrigin(at.p, at.ng, dirs[k], at.errorBound), dirs[k]};
                const double tMax =
                    k == 0 ? glm::length(d.lights[0].position - ray.origin) : math::kInfinity;
                INFO("pixel " << x << ", " << y << " ray " << k);
                shapes::SurfaceHit plain, hinted;
                const bool a = g.Intersect(ray, 0.0, tMax, &plain, false);
                const bool b = g.Intersect(ray, 0.0, tMax, &hinted, false, &start);
                ++rays;
                REQUIRE(a == b);
                const auto blocks = [](const shapes::SurfaceHit&) { return true; };
                const auto clear = [](const shapes::SurfaceHit&) { return false; };
                CHECK(g.Occluded(ray, 0.0, tMax, blocks) ==
                      g.Occluded(ray, 0.0, tMax, blocks, &start));
                CHECK(g.Occluded(ray, 0.0, tMax, clear) ==
                      g.Occluded(ray, 0.0, tMax, clear, &start));
                if (!a) continue;
                ++hits;
                CHECK(plain.primitive == hinted.primitive);
                CHECK(SameBits(plain.t, hinted.t));
                CHECK(SameBits(plain.uv.x, hinted.uv.x));
                CHECK(SameBits(plain.uv.y, hinted.uv.y));
                if (plain.primitive == at.primitive) ++sameNurbs;
            }
        }
    INFO("leaving " << leaving << " rays " << rays << " hits " << hits << " same patch again "
                    << sameNurbs);
    CHECK(leaving > 300);
    CHECK(hits > 100);
    CHECK(sameNurbs > 10);  // the bowl sees itself
}
