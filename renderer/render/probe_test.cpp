// Probe()'s Newton trace (renderer/methods/newton_trace.h) against the hit it explains.
// ctest-requires: gl
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <span>

#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"
#include "renderer/render/render.h"

using namespace nsc;
using namespace nsc::render;

namespace {

constexpr int kW = 64, kH = 48;

// A bicubic hump over [-1, 1]^2 at z = 0, bulging towards the camera, in front of nothing.
scene::Description HumpScene() {
    const scene::NurbsPatch patch = nurbs::testing::BumpPatch(0.0, -0.9);
    scene::Description d;
    d.camera.location = {0.1, 0.05, -3};
    d.camera.right = {4.0 / 3.0, 0, 0};
    scene::Light l;
    l.position = {2, 3, -4};
    d.lights.push_back(l);
    scene::Object o;
    o.shape = patch;
    d.objects.push_back(o);
    return d;
}

ProbeResult ProbeWith(scene::NurbsMethod method, double x, double y) {
    Options o;
    o.width = kW;
    o.height = kH;
    o.threads = 1;
    o.cameraMethod = method;
    return Probe(HumpScene(), o, x, y);
}

int Count(const NewtonTrace& t, TraceKind kind) {
    int n = 0;
    for (const TraceEvent& e : t.events) n += e.kind == kind;
    return n;
}

// The start whose End converged to the reported hit: the last converged End, and the Newton
// steps (iterations and perturbations) between it and the Start before it.
struct Winner {
    const TraceEvent* start = nullptr;
    const TraceEvent* end = nullptr;
    int iterations = 0, perturbations = 0;
};

Winner FindWinner(const NewtonTrace& t) {
    Winner w;
    int iterations = 0, perturbations = 0;
    const TraceEvent* start = nullptr;
    for (const TraceEvent& e : t.events) {
        if (e.kind == TraceKind::Start) start = &e, iterations = perturbations = 0;
        iterations += e.kind == TraceKind::Iteration;
        perturbations += e.kind == TraceKind::Perturbation;
        if (e.kind == TraceKind::End && e.end == TraceEnd::Converged)
            w = {start, &e, iterations, perturbations};
    }
    return w;
}

}  // namespace

TEST_CASE("probe: the seed-map trace explains the hit", "[render][probe][seedmap]") {
    const ProbeResult p = ProbeWith(scene::NurbsMethod::SeedMap, kW / 2 + 3.5, kH / 2 - 2.5);
    REQUIRE(p.hit);
    REQUIRE(p.method == IdOf(scene::NurbsMethod::SeedMap));  // no fallback
    REQUIRE(Count(p.trace, TraceKind::NoMap) == 0);
    // The pixel's own seed, then one Newton start on the patch.
    REQUIRE(!p.trace.events.empty());
    const TraceEvent& seed = p.trace.events.front();
    CHECK(seed.kind == TraceKind::Seed);
    CHECK_FALSE(seed.neighbour);
    CHECK(seed.pixelX == kW / 2 + 3);
    CHECK(seed.pixelY == kH / 2 - 3);
    CHECK(seed.object == 0);
    const Winner w = FindWinner(p.trace);
    REQUIRE(w.end != nullptr);
    REQUIRE(w.start != nullptr);
    // Newton steps in the trace = the hit's iterations, and the End counts them too.
    CHECK(w.iterations == p.iterations);
    CHECK(w.end->count == p.iterations);
    CHECK(p.iterations >= 1);  // the seed is a tessellation's: not already a root
    // The last residual is below the tolerance; the first was not.
    CHECK(w.end->residual <= w.start->tolerance);
    const TraceEvent* first = nullptr;
    for (const TraceEvent& e : p.trace.events)
        if (e.kind == TraceKind::Iteration && !first) first = &e;
    REQUIRE(first);
    CHECK(first->residual > w.start->tolerance);
    CHECK(first->det != 0);
    // The trace starts at the seed (clamped into the domain) and ends at the reported (u, v).
    CHECK(w.start->u == Approx(seed.u).margin(1e-6));
    CHECK(w.start->v == Approx(seed.v).margin(1e-6));
    CHECK(w.end->u == p.uv.x);
    CHECK(w.end->v == p.uv.y);
    CHECK(w.end->t == p.t);
    // Each step moves (u, v) by the step it reports.
    const TraceEvent* prev = nullptr;
    for (const TraceEvent& e : p.trace.events) {
        if (prev && (e.kind == TraceKind::Iteration || e.kind == TraceKind::End)) {
            CHECK(e.u == Approx(prev->u + prev->step.x).margin(1e-12));
            CHECK(e.v == Approx(prev->v + prev->step.y).margin(1e-12));
        }
        prev = e.kind == TraceKind::Iteration ? &e : nullptr;
    }
    // Nothing is traced outside Probe().
    CHECK(ActiveTrace() == nullptr);
}

TEST_CASE("probe: at a silhouette the trace shows neighbour seeds or the fallback",
          "[render][probe][seedmap]") {
    // Find pixels on the patch's outline: misses next to hits (alpha of a render).
    Options o;
    o.width = kW;
    o.height = kH;
    o.threads = 1;
    o.cameraMethod = scene::NurbsMethod::SeedMap;
    const Image img = Render(HumpScene(), o);
    auto hitAt = [&](int x, int y) { return img.rgba[(std::size_t(y) * kW + x) * 4 + 3] > 0; };
    int probed = 0, withNeighbourSeeds = 0;
    for (int y = 1; y + 1 < kH && probed < 6; ++y)
        for (int x = 1; x + 1 < kW && probed < 6; ++x) {
            if (hitAt(x, y) ||
                !(hitAt(x - 1, y) || hitAt(x + 1, y) || hitAt(x, y - 1) || hitAt(x, y + 1)))
                continue;
            ++probed;
            const ProbeResult p = ProbeWith(scene::NurbsMethod::SeedMap, x + 0.5, y + 0.5);
            INFO("pixel " << x << "," << y << ": " << p.trace.events.size() << " events");
            CHECK_FALSE(p.hit);  // the same answer as the render
            int neighbours = 0;
            for (const TraceEvent& e : p.trace.events)
                neighbours += e.kind == TraceKind::Seed && e.neighbour;
            withNeighbourSeeds += neighbours > 0;
            auto counter = [&](const char* k) {
                return p.counters.count(k) ? p.counters.at(k) : 0u;
            };
            CHECK(counter("seedmap.neighbour_seeds") == std::uint64_t(neighbours));
            // Every Newton start ends, and every seed that found nothing was settled: by the
            // silhouette rule (no seed of its own) or by clip.
            CHECK(Count(p.trace, TraceKind::End) == Count(p.trace, TraceKind::Start));
            CHECK(Count(p.trace, TraceKind::SilhouetteMiss) + Count(p.trace, TraceKind::Fallback) ==
                  Count(p.trace, TraceKind::Seed));
        }
    REQUIRE(probed == 6);
    CHECK(withNeighbourSeeds > 0);
}

TEST_CASE("probe: martin traces the leaves it tried", "[render][probe][martin]") {
    const ProbeResult p = ProbeWith(scene::NurbsMethod::Martin, kW / 2 + 3.5, kH / 2 - 2.5);
    REQUIRE(p.hit);
    REQUIRE(p.method == IdOf(scene::NurbsMethod::Martin));
    CHECK(Count(p.trace, TraceKind::Start) >= 1);
    CHECK(std::uint64_t(Count(p.trace, TraceKind::Start)) == p.counters.at("martin.starts"));
    CHECK(std::uint64_t(Count(p.trace, TraceKind::Iteration) +
                        Count(p.trace, TraceKind::Perturbation)) ==
          p.counters.at("martin.iterations"));
    const Winner w = FindWinner(p.trace);
    REQUIRE(w.end != nullptr);
    CHECK(w.iterations + w.perturbations == p.iterations);
    CHECK(w.end->residual < w.start->tolerance);
    CHECK(w.end->u == p.uv.x);
    CHECK(w.end->v == p.uv.y);
}

TEST_CASE("probe: clip reports its steps and roots", "[render][probe][clip]") {
    const ProbeResult p = ProbeWith(scene::NurbsMethod::Clip, kW / 2 + 3.5, kH / 2 - 2.5);
    REQUIRE(p.hit);
    REQUIRE(p.method == IdOf(scene::NurbsMethod::Clip));
    REQUIRE(Count(p.trace, TraceKind::ClipSummary) == 1);
    const TraceEvent* summary = nullptr;
    bool rootAtHit = false;
    for (const TraceEvent& e : p.trace.events) {
        if (e.kind == TraceKind::ClipSummary) summary = &e;
        if (e.kind == TraceKind::ClipRoot && e.u == p.uv.x && e.v == p.uv.y && e.t == p.t)
            rootAtHit = true;
    }
    CHECK(summary->count == p.iterations);  // clip's iterations are its steps
    CHECK(summary->roots == Count(p.trace, TraceKind::ClipRoot));
    CHECK(summary->roots >= 1);
    CHECK(rootAtHit);
    CHECK_FALSE(summary->exhausted);
}

TEST_CASE("probe: a miss far from any surface has an empty or seedless trace", "[render][probe]") {
    const ProbeResult p = ProbeWith(scene::NurbsMethod::SeedMap, 0.5, 0.5);
    CHECK_FALSE(p.hit);
    CHECK(Count(p.trace, TraceKind::Start) == 0);
    CHECK(Count(p.trace, TraceKind::NoMap) == 0);  // the map answered, and held no seed here
}

namespace {

// NewtonFromSeed on one surface with the trace set, as IntersectCamera runs it (no seed map
// needed: the tolerance is then the relative one).
struct SeedRun {
    bool hit = false;
    NurbsHit h;
    SeedMapMethod::Counts counts;
    NewtonTrace trace;
};

SeedRun NewtonWithTrace(const nurbs::Surface& surface, const WorldRay& ray, double u0, double v0) {
    NurbsInstance inst;
    inst.surface = &surface;
    inst.objectIndex = inst.instanceIndex = 0;
    SeedMapMethod method;
    method.Build(std::span<const NurbsInstance>(&inst, 1));
    SeedRun r;
    TraceScope scope(&r.trace);
    r.hit = method.NewtonFromSeed(0, ray, u0, v0, 1.0, 0.0, HUGE_VAL, &r.h, &r.counts);
    return r;
}

}  // namespace

TEST_CASE("probe: the trace shows hand-overs between spans", "[render][probe][seedmap]") {
    // A flat plane z = 0 over [-1, 1]^2 as a cubic B-spline with two spans in u (pieces 0, 1).
    std::vector<glm::dvec4> points;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) points.push_back({-1 + 0.5 * i, -1 + 2.0 * j / 3, 0, 1});
    const nurbs::Surface plane(4, 4, 5, 4, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {}, points);
    // The ray meets the plane at x = 0.6 (u > 0.5); the seed lies on the first span.
    const SeedRun r = NewtonWithTrace(plane, {{0.6, 0.1, -2}, {0, 0, 1}}, 0.2, 0.5);
    REQUIRE(r.hit);
    CHECK(r.h.uv.x > 0.5);
    CHECK(Count(r.trace, TraceKind::Handover) == int(r.counts.handovers));
    CHECK(r.counts.handovers >= 1);
    CHECK(Count(r.trace, TraceKind::Iteration) == r.h.iterations);
    REQUIRE(!r.trace.events.empty());
    CHECK(r.trace.events.back().end == TraceEnd::Converged);
    const auto handover =
        std::find_if(r.trace.events.begin(), r.trace.events.end(),
                     [](const TraceEvent& e) { return e.kind == TraceKind::Handover; });
    REQUIRE(handover != r.trace.events.end());
    CHECK(r.trace.events.front().kind == TraceKind::Start);
    CHECK(r.trace.events.front().piece != handover->piece);  // from the seed's span to the other
}

TEST_CASE("probe: the trace shows perturbations of a singular Jacobian",
          "[render][probe][seedmap]") {
    // A dome whose first row of control points collapses to its apex: at u = 0 the surface
    // does not move with v, so the Jacobian there is singular.
    std::vector<glm::dvec4> points;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double r = i / 3.0, a = M_PI / 2 * j / 3.0;
            points.push_back({r * std::cos(a), r * std::sin(a), i == 0 ? 1.0 : 1.0 - r * r, 1});
        }
    const nurbs::Surface dome(4, 4, 4, 4, {}, {}, points);
    const SeedRun r = NewtonWithTrace(dome, {{0.2, 0.25, 3}, {0, 0, -1}}, 0.0, 0.5);
    CHECK(r.counts.perturbations >= 1);
    CHECK(Count(r.trace, TraceKind::Perturbation) == int(r.counts.perturbations));
    REQUIRE(r.hit);
    CHECK(r.trace.events.back().end == TraceEnd::Converged);
    CHECK(r.trace.events.back().u == r.h.uv.x);
    CHECK(r.trace.events.back().v == r.h.uv.y);
}
