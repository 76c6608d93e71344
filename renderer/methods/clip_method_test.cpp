// Bézier clipping: exact sphere and torus, random surfaces, poles, folds; the projected net
// against the kernel's evaluator.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/method_test_support.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;
using nsc::render::testing::Instance;
using nsc::render::testing::RandomUnit;

namespace {

// Analytic nearest sphere root with t > 0.
bool SphereRoot(const glm::dvec3& o, const glm::dvec3& d, double r, double* t) {
    const double b = glm::dot(o, d), c = glm::dot(o, o) - r * r, a = glm::dot(d, d);
    const double disc = b * b - a * c;
    if (disc < 0) return false;
    const double s = std::sqrt(disc);
    const double t0 = (-b - s) / a, t1 = (-b + s) / a;
    *t = t0 > 1e-9 ? t0 : t1;
    return *t > 1e-9;
}

}  // namespace

TEST_CASE("projected net matches the kernel's homogeneous derivatives", "[methods][clip]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const nurbs::Surface s = nurbs::testing::RandomSurface(
            rng, 2 + trial % 4, 2 + (trial / 2) % 4, 6, 5, true, 0.2, 5.0);
        const PieceSet set(s);
        REQUIRE(set.PieceCount() > 0);
        const RayPlanes planes(glm::dvec3(uni(rng), uni(rng), 3.0), RandomUnit(rng));
        for (int i = 0; i < 20; ++i) {
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            const double u = ur.x + uni(rng) * (ur.y - ur.x), v = vr.x + uni(rng) * (vr.y - vr.x);
            const int k = set.FindPiece(u, v);
            REQUIRE(k >= 0);
            const nurbs::BezierPatch& p = set.Piece(k);
            REQUIRE(u >= p.u0);
            REQUIRE(u <= p.u1);
            glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
            ProjectNet(planes, p.points.data(), int(p.points.size()), net);
            const ProjectedEval e = EvaluateNet(
                net, p.degreeU, p.degreeV, (u - p.u0) / (p.u1 - p.u0), (v - p.v0) / (p.v1 - p.v0));
            const nurbs::HomogeneousDerivs h = s.EvaluateHomogeneousDerivs(u, v, 1);
            const glm::dvec2 g = planes.Project(h.S), gu = planes.Project(h.Su),
                             gv = planes.Project(h.Sv);
            const double scale = 1 + glm::length(g) + glm::length(gu) + glm::length(gv);
            CHECK(glm::length(e.g - g) < 1e-10 * scale);
            CHECK(glm::length(e.gs / (p.u1 - p.u0) - gu) < 1e-9 * scale);
            CHECK(glm::length(e.gr / (p.v1 - p.v0) - gv) < 1e-9 * scale);
        }
    }
}

TEST_CASE("clip: exact NURBS sphere, hits at the radius", "[methods][clip]") {
    const double R = 1.7;
    const nurbs::Surface sphere = nurbs::MakeSphere(R);
    const NurbsInstance inst = Instance(sphere);
    ClipOptions tight;
    tight.paramTolerance = 1e-10;
    ClipMethod clip(tight);
    clip.Build({&inst, 1});
    std::mt19937_64 rng(3);
    MethodCounters counters;
    int hits = 0, misses = 0;
    for (int i = 0; i < 400; ++i) {
        const glm::dvec3 o = 4.0 * RandomUnit(rng);
        // Aim at a random point near the sphere (some rays miss).
        const glm::dvec3 target = 1.3 * R * RandomUnit(rng) *
                                  std::cbrt(std::uniform_real_distribution<double>(0, 1)(rng));
        const glm::dvec3 d = target - o;
        double tRef = 0;
        const bool expect = SphereRoot(o, d, R, &tRef);
        NurbsHit hit;
        const bool got = clip.Intersect(inst, {o, d}, 1e-9, HUGE_VAL, &hit, counters);
        INFO("ray " << i);
        // Grazing rays within 1e-7 of tangency may go either way.
        const double b = glm::dot(o, glm::normalize(d));
        const double miss = std::sqrt(std::max(0.0, glm::dot(o, o) - b * b)) - R;
        if (std::abs(miss) < 1e-7) continue;
        REQUIRE(got == expect);
        if (!got) {
            ++misses;
            continue;
        }
        ++hits;
        const glm::dvec3 p = o + hit.t * d;
        CHECK(std::abs(glm::length(p) - R) < 1e-9);
        CHECK(hit.t == Approx(tRef).epsilon(1e-9));
        // Reported (u,v) evaluates to the hit point; the normal is radial.
        CHECK(glm::length(sphere.Evaluate(hit.uv.x, hit.uv.y) - p) < 1e-9);
        CHECK(std::abs(glm::dot(sphere.Normal(hit.uv.x, hit.uv.y), p / R)) > 1 - 1e-9);
        CHECK(hit.method == IdOf(scene::NurbsMethod::Clip));
    }
    INFO("hits " << hits << " misses " << misses);
    CHECK(hits > 100);
    CHECK(misses > 30);
}

TEST_CASE("clip: torus, all roots on the surface and the nearest first", "[methods][clip]") {
    const double R = 2.0, r = 0.6;
    const nurbs::Surface torus = nurbs::MakeTorus(R, r);
    const NurbsInstance inst = Instance(torus);
    ClipMethod clip;
    clip.Build({&inst, 1});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    int fourRoots = 0;
    for (int i = 0; i < 300; ++i) {
        const double u = uni(rng), v = uni(rng);
        const glm::dvec3 target = torus.Evaluate(u, v);
        const glm::dvec3 o = 6.0 * RandomUnit(rng);
        const glm::dvec3 d = target - o;  // t = 1 is a root
        const auto roots = clip.AllRoots(inst, {o, d}, 1e-9, HUGE_VAL);
        REQUIRE(!roots.empty());
        bool sawTarget = false;
        for (const ClipRoot& root : roots) {
            const glm::dvec3 p = o + root.t * d;
            const double ring = std::sqrt(p.x * p.x + p.z * p.z) - R;
            CHECK(std::abs(std::sqrt(ring * ring + p.y * p.y) - r) < 1e-9);
            if (std::abs(root.t - 1.0) < 1e-8) sawTarget = true;
        }
        CHECK(sawTarget);
        CHECK(roots.front().t <= 1.0 + 1e-8);
        if (roots.size() == 4) ++fourRoots;
        NurbsHit hit;
        MethodCounters c;
        REQUIRE(clip.Intersect(inst, {o, d}, 1e-9, HUGE_VAL, &hit, c));
        CHECK(hit.t == Approx(roots.front().t).epsilon(1e-12));
    }
    CHECK(fourRoots > 5);
}

TEST_CASE("clip: transformed instances and random surfaces", "[methods][clip]") {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (int trial = 0; trial < 12; ++trial) {
        const nurbs::Surface s =
            nurbs::testing::RandomSurface(rng, 2 + trial % 3, 3 + trial % 2, 6, 6, true, 0.3, 3.0);
        NurbsInstance inst = Instance(s);
        const double scale = 0.5 + 3 * uni(rng);
        inst.worldFromObject = glm::dmat4(scale);
        inst.worldFromObject[3] = glm::dvec4(uni(rng), 2 * uni(rng), -uni(rng), 1.0);
        inst.worldFromObject[0][1] = 0.3;  // shear
        inst.objectFromWorld = glm::inverse(inst.worldFromObject);
        ClipMethod clip;
        clip.Build({&inst, 1});
        MethodCounters c;
        for (int i = 0; i < 40; ++i) {
            const glm::dvec2 ur = s.URange(), vr = s.VRange();
            const double u = ur.x + uni(rng) * (ur.y - ur.x), v = vr.x + uni(rng) * (vr.y - vr.x);
            const glm::dvec3 target =
                glm::dvec3(inst.worldFromObject * glm::dvec4(s.Evaluate(u, v), 1));
            const glm::dvec3 o = target + 8.0 * RandomUnit(rng);
            const glm::dvec3 d = target - o;
            NurbsHit hit;
            INFO("trial " << trial << " ray " << i);
            REQUIRE(clip.Intersect(inst, {o, d}, 1e-9, HUGE_VAL, &hit, c));
            CHECK(hit.t <= 1.0 + 1e-7);
            const glm::dvec3 p = o + hit.t * d;
            const glm::dvec3 q =
                glm::dvec3(inst.worldFromObject * glm::dvec4(s.Evaluate(hit.uv.x, hit.uv.y), 1));
            CHECK(glm::length(p - q) < 1e-8 * scale);
        }
        CHECK(c["clip.exhausted"] == 0);
    }
}

TEST_CASE("clip: rays through a sphere pole (collapsed edge)", "[methods][clip]") {
    const nurbs::Surface sphere = nurbs::MakeSphere(1.0);
    const NurbsInstance inst = Instance(sphere);
    ClipMethod clip;
    clip.Build({&inst, 1});
    MethodCounters c;
    for (double off : {0.0, 1e-12, 1e-7, 1e-4, 1e-2}) {
        NurbsHit hit;
        INFO("offset " << off);
        REQUIRE(clip.Intersect(inst, {{off, 5.0, 0.3 * off}, {0, -1, 0}}, 1e-9, HUGE_VAL, &hit, c));
        const glm::dvec3 p = glm::dvec3(off, 5.0, 0.3 * off) + hit.t * glm::dvec3(0, -1, 0);
        CHECK(std::abs(glm::length(p) - 1.0) < 1e-9);
        CHECK(p.y > 0.9);
        NurbsHit south;
        REQUIRE(clip.Intersect(inst, {{off, -5.0, 0}, {0, 1, 0}}, 1e-9, HUGE_VAL, &south, c));
        CHECK(south.t == Approx(4.0).margin(1e-4));
    }
    CHECK(c["clip.exhausted"] == 0);
}

TEST_CASE("clip: a folded patch is hit twice, nearest root wins", "[methods][clip]") {
    // A U-shaped cubic in x-z extruded along y: a ray along +x at z = 0.25 crosses both arms.
    std::vector<glm::dvec4> pts;
    const glm::dvec2 profile[4] = {{0, 1}, {3, -1.5}, {-3, -1.5}, {0.5, 1}};  // crosses itself
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) pts.emplace_back(profile[i].x, double(j), profile[i].y, 1.0);
    const nurbs::Surface s(4, 2, 4, 2, {}, {}, pts);
    const NurbsInstance inst = Instance(s);
    ClipMethod clip;
    clip.Build({&inst, 1});
    const WorldRay ray{{-5, 0.5, -0.2}, {1, 0, 0}};
    const auto roots = clip.AllRoots(inst, ray, 0, HUGE_VAL);
    REQUIRE(roots.size() >= 2);
    NurbsHit hit;
    MethodCounters c;
    REQUIRE(clip.Intersect(inst, ray, 0, HUGE_VAL, &hit, c));
    CHECK(hit.t == Approx(roots.front().t).epsilon(1e-12));
    CHECK(hit.t < roots[1].t);
    // From the far side, the other arm is nearest.
    NurbsHit back;
    REQUIRE(clip.Intersect(inst, {{5, 0.5, -0.2}, {-1, 0, 0}}, 0, HUGE_VAL, &back, c));
    CHECK(5 - back.t == Approx(-5 + roots.back().t).margin(1e-9));
}

TEST_CASE("clip: weights of 1e-3..1e3, hits on the surface at the default tolerance",
          "[methods][clip]") {
    // The stability suite's graded patch: flat (x from i, y and z from j), weights 10^(-3+2i)
    // along u, so nearly all of it lies in u < 0.02 where W is tiny. Stopping tests in G or
    // parameter units alone returned points 1e-2 off the ray there.
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            pts.emplace_back(0.9 + 0.45 * i, 0.05 * j, -0.7 + 0.5 * j, std::pow(10.0, -3 + 2 * i));
    const nurbs::Surface s(4, 4, 4, 4, {}, {}, pts);
    const NurbsInstance inst = Instance(s);
    ClipMethod clip;  // default paramTolerance
    clip.Build({&inst, 1});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    MethodCounters c;
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
        const double u = (i % 2 ? 0.02 : 1.0) * uni(rng), v = uni(rng);
        const glm::dvec3 target = s.Evaluate(u, v);
        const glm::dvec3 o(0, 3.4, -4.6);  // the suite's camera
        NurbsHit hit;
        INFO("u v " << u << " " << v);
        REQUIRE(clip.Intersect(inst, {o, target - o}, 1e-9, HUGE_VAL, &hit, c));
        // The patch is planar: the ray meets it once, at target.
        worst = std::max(worst, glm::length(o + hit.t * (target - o) - target));
        CHECK(glm::length(s.Evaluate(hit.uv.x, hit.uv.y) - target) < 1e-9);
    }
    CHECK(worst < 1e-9);
    CHECK(c["clip.exhausted"] == 0);
}

TEST_CASE("factory names the methods", "[methods]") {
    auto cam = CreateNurbsMethod(scene::NurbsMethod::Default, true);
    REQUIRE(cam);
    CHECK(std::string(cam->Name()) == "seedmap");
    CHECK(dynamic_cast<CameraNurbsMethod*>(cam.get()) != nullptr);
    auto sec = CreateNurbsMethod(scene::NurbsMethod::Default, false);
    REQUIRE(sec);
    CHECK(std::string(sec->Name()) == "clip");
    CHECK(std::string(CreateNurbsMethod(scene::NurbsMethod::Clip, true)->Name()) == "clip");
}
