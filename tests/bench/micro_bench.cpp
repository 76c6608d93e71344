// nsc_micro_bench: micro-benchmarks of the NURBS kernels (issue 7), on Google Benchmark.
//
// A benchmark, not a test: it prints a table of rates. The kernels, each through its public
// interface (renderer/nurbs/, renderer/methods/):
// - Surface::EvaluateDerivs(u, v, 1), point and first partials, per second, on three surfaces
//   that span the kernel's cases: a bicubic teapot patch (Newell's rim), a rational degree-2
//   surface of revolution (9-point circle x quadratic profile) and a degree-7 patch with
//   non-uniform knots (repeated interior knots included);
// - SeedMapMethod::NewtonFromSeed per second, from good seeds: the seed is the true (u, v) of
//   the aimed-at point moved by about a pixel's worth, as the seed map delivers it;
// - ClipMethod::Intersect per second (Bézier clipping with its final Newton polish) on the same
//   rays;
// - the seed-map build (SeedMapMethod::BuildForCamera at 512x512) for 100, 1,000 and 10,000
//   small bicubic patches, per thousand patches, split into the phases the method reports
//   (seedmap.tessellate, seedmap.raster; the one-time seedmap.gl_load and seedmap.gl_context).
// Every benchmark also checks that the work it times did what it should (the rays hit, Newton
// converged, the map exists): the process exits 1 otherwise, so `ctest -R bench.micro_smoke`
// (a run with a tiny time budget) can fail. Options are Google Benchmark's, e.g.
//   nsc_micro_bench --benchmark_filter=Newton --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;

namespace {

int g_failures = 0;  // checks that failed; main() turns them into the exit code

void Fail(benchmark::State& state, const std::string& what) {
    ++g_failures;
    std::fprintf(stderr, "nsc_micro_bench: check failed: %s\n", what.c_str());
    state.SkipWithError(what.c_str());
}

// ---- the three surfaces ----

nurbs::Surface TeapotPatch() {
    // Newell's first patch (the rim): bicubic, non-rational, one Bézier piece.
    return nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teapot.txt")).at(0);
}

nurbs::Surface Revolve() {
    // u: the exact circle (9 points, quadratic, rational); v: a quadratic profile of two spans.
    const double s = std::sqrt(0.5);
    const double cx[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, cz[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    const double cw[9] = {1, s, 1, s, 1, s, 1, s, 1};
    const double r[4] = {1.0, 1.5, 1.2, 0.5}, y[4] = {0.0, 0.6, 1.4, 2.0};
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 9; ++i) pts.emplace_back(r[j] * cx[i], y[j], r[j] * cz[i], cw[i]);
    return nurbs::Surface(3, 3, 9, 4, {0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1},
                          {0, 0, 0, .5, 1, 1, 1}, pts);
}

nurbs::Surface Degree7() {
    // A smooth height field over a 12x12 net, degree 7 both ways, random non-uniform knots.
    std::mt19937_64 rng(7);
    const int n = 12;
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = 2.0 * i / (n - 1) - 1, z = 2.0 * j / (n - 1) - 1;
            pts.emplace_back(x, 0.25 * std::sin(3 * x) * std::cos(2 * z), z, 1.0);
        }
    return nurbs::Surface(8, 8, n, n, nurbs::testing::RandomKnots(rng, n, 8, true),
                          nurbs::testing::RandomKnots(rng, n, 8, true), pts);
}

const nurbs::Surface& SurfaceByIndex(int which) {
    static const nurbs::Surface s[3] = {TeapotPatch(), Revolve(), Degree7()};
    return s[which];
}

const char* kSurfaceNames[3] = {"teapot_bicubic", "revolve_rational_deg2", "deg7_nonuniform"};

// ---- surface evaluation ----

void BM_EvaluateDerivs(benchmark::State& state) {
    const nurbs::Surface& s = SurfaceByIndex(int(state.range(0)));
    state.SetLabel(kSurfaceNames[state.range(0)]);
    std::mt19937_64 rng(1);
    const glm::dvec2 ur = s.URange(), vr = s.VRange();
    std::uniform_real_distribution<double> du(ur.x, ur.y), dv(vr.x, vr.y);
    std::vector<glm::dvec2> uv(4096);
    for (auto& p : uv) p = {du(rng), dv(rng)};
    std::size_t i = 0;
    double check = 0;
    for (auto _ : state) {
        const nurbs::SurfaceDerivs d = s.EvaluateDerivs(uv[i].x, uv[i].y, 1);
        benchmark::DoNotOptimize(d);
        check += d.Su.x;
        i = (i + 1) & 4095;
    }
    state.SetItemsProcessed(state.iterations());
    if (!std::isfinite(check)) Fail(state, "non-finite derivative");
}
BENCHMARK(BM_EvaluateDerivs)->DenseRange(0, 2);

// ---- rays aimed at known surface points, for Newton and clip ----

struct AimedRays {
    NurbsInstance instance;
    scene::Camera camera;
    int size = 512;
    struct Ray {
        WorldRay ray;
        glm::dvec2 trueUv, seedUv;
        double depth;
    };
    std::vector<Ray> rays;
};

/// A camera two diagonals away from the surface, and rays through the pixels of random surface
/// points; each seed is the true (u, v) moved by about one pixel's worth of parameter.
AimedRays Aim(const nurbs::Surface& s) {
    AimedRays a;
    a.instance.surface = &s;
    a.instance.objectIndex = a.instance.instanceIndex = 0;
    const nurbs::Bounds3 b = s.HullBounds();
    const glm::dvec3 c = 0.5 * (b.lo + b.hi);
    const double diag = glm::length(b.hi - b.lo);
    a.camera.location = c + diag * glm::dvec3(0.3, 0.8, -1.8);
    a.camera.direction = glm::normalize(c - a.camera.location);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), a.camera.direction));
    a.camera.right = 0.6 * right;
    a.camera.up = 0.6 * glm::normalize(glm::cross(a.camera.direction, right));
    const CameraProjection proj(a.camera);
    std::mt19937_64 rng(2);
    const glm::dvec2 ur = s.URange(), vr = s.VRange();
    std::uniform_real_distribution<double> du(ur.x, ur.y), dv(vr.x, vr.y), jitter(-1, 1);
    const double pixU = (ur.y - ur.x) / 200, pixV = (vr.y - vr.x) / 200;  // ~200 px across
    while (a.rays.size() < 2048) {
        const glm::dvec2 uv(du(rng), dv(rng));
        const glm::dvec3 q = proj.ToCamera(s.Evaluate(uv.x, uv.y));
        if (!(q.z > 0)) continue;
        const glm::dvec2 px = proj.ImageOf(q, a.size, a.size);
        if (px.x < 0 || px.y < 0 || px.x >= a.size || px.y >= a.size) continue;
        AimedRays::Ray r;
        r.ray = proj.RayThrough(px.x, px.y, a.size, a.size);
        r.trueUv = uv;
        r.seedUv = {std::clamp(uv.x + pixU * jitter(rng), ur.x, ur.y),
                    std::clamp(uv.y + pixV * jitter(rng), vr.x, vr.y)};
        r.depth = q.z;
        a.rays.push_back(r);
    }
    return a;
}

void BM_NewtonFromSeed(benchmark::State& state) {
    const nurbs::Surface& s = SurfaceByIndex(int(state.range(0)));
    state.SetLabel(kSurfaceNames[state.range(0)]);
    const AimedRays a = Aim(s);
    SeedMapMethod method;
    method.Build(std::span<const NurbsInstance>(&a.instance, 1));
    method.BuildForCamera(a.camera, a.size, a.size);  // sets the pixel footprint (tolerance)
    SeedMapMethod::Counts counts;
    std::size_t i = 0;
    std::int64_t converged = 0;
    for (auto _ : state) {
        const AimedRays::Ray& r = a.rays[i];
        NurbsHit hit;
        converged += method.NewtonFromSeed(0, r.ray, r.seedUv.x, r.seedUv.y, r.depth, 1e-9,
                                           HUGE_VAL, &hit, &counts);
        benchmark::DoNotOptimize(hit);
        i = (i + 1) % a.rays.size();
    }
    const double rate = double(converged) / double(state.iterations());
    state.SetItemsProcessed(state.iterations());
    state.counters["converged"] = rate;
    state.counters["iter/solve"] =
        double(counts.iterations) / double(std::max<std::int64_t>(converged, 1));
    // Good seeds on smooth surfaces: nearly every solve converges (a few rays graze).
    if (rate < 0.95)
        Fail(state, "Newton converged on only " + std::to_string(rate) + " of good seeds");
}
BENCHMARK(BM_NewtonFromSeed)->DenseRange(0, 2);

void BM_ClipIntersect(benchmark::State& state) {
    const nurbs::Surface& s = SurfaceByIndex(int(state.range(0)));
    state.SetLabel(kSurfaceNames[state.range(0)]);
    const AimedRays a = Aim(s);
    ClipMethod clip;
    clip.Build(std::span<const NurbsInstance>(&a.instance, 1));
    MethodCounters counters;
    std::size_t i = 0;
    std::int64_t hits = 0;
    for (auto _ : state) {
        NurbsHit hit;
        hits += clip.Intersect(a.instance, a.rays[i].ray, 1e-9, HUGE_VAL, &hit, counters);
        benchmark::DoNotOptimize(hit);
        i = (i + 1) % a.rays.size();
    }
    const double rate = double(hits) / double(state.iterations());
    state.SetItemsProcessed(state.iterations());
    state.counters["hit"] = rate;
    // Every ray was aimed at a point of the surface: clip finds all roots, so all must hit.
    if (rate < 0.999) Fail(state, "clip hit only " + std::to_string(rate) + " of aimed rays");
}
BENCHMARK(BM_ClipIntersect)->DenseRange(0, 2);

// ---- the seed-map build ----

/// n small bicubic patches tiling a square (gentle bumps, so each patch is curved), seen
/// square-on so that all of them are in view of a 512x512 image.
struct PatchGrid {
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    scene::Camera camera;

    explicit PatchGrid(int n) {
        const int g = int(std::ceil(std::sqrt(double(n))));
        surfaces.reserve(n);
        for (int k = 0; k < n; ++k) {
            const int a = k % g, b = k / g;
            std::vector<glm::dvec4> pts;
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) {
                    const double x = (a + i / 3.0) / g * 2 - 1, y = (b + j / 3.0) / g * 2 - 1;
                    const double bump = (i == 1 || i == 2) && (j == 1 || j == 2) ? 0.3 / g : 0.0;
                    pts.emplace_back(x, y, -bump, 1.0);
                }
            surfaces.emplace_back(4, 4, 4, 4, std::vector<double>{}, std::vector<double>{}, pts);
        }
        for (int k = 0; k < n; ++k) {
            NurbsInstance in;
            in.surface = &surfaces[k];
            in.objectIndex = in.instanceIndex = k;
            instances.push_back(in);
        }
        camera.location = {0, 0, -3};
        camera.direction = {0, 0, 1};
        camera.right = {0.75, 0, 0};
        camera.up = {0, 0.75, 0};
    }
};

void BM_SeedMapBuild(benchmark::State& state) {
    const int n = int(state.range(0));
    const PatchGrid grid(n);
    SeedMapMethod method;
    const auto p0 = std::chrono::steady_clock::now();
    method.Build(grid.instances);  // Bézier pieces per patch: once per scene, not per camera
    const double pieces =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
    method.BuildForCamera(grid.camera, 512, 512);  // loads GL and creates the context once
    std::map<std::string, double> once;
    method.ReportTimings(once);
    if (!method.BuildStats().haveMap) {
        Fail(state, "no seed map: " + method.Warning());
        for (auto _ : state) {
        }
        return;
    }
    double tess = 0, raster = 0, total = 0;
    for (auto _ : state) {
        method.BuildForCamera(grid.camera, 512, 512);
        const SeedMapBuildStats& b = method.BuildStats();
        tess += b.tessellateSeconds, raster += b.rasterSeconds, total += b.totalSeconds;
    }
    const double it = double(state.iterations()), per1k = 1e6 / n;  // s -> ms per 1,000 patches
    state.counters["ms/1k"] = total / it * per1k;
    state.counters["tess_ms/1k"] = tess / it * per1k;
    state.counters["raster_ms/1k"] = raster / it * per1k;
    state.counters["pieces_ms/1k"] = pieces * per1k;
    state.counters["gl_load_ms"] = 1e3 * once["seedmap.gl_load"];
    state.counters["gl_ctx_ms"] = 1e3 * once["seedmap.gl_context"];
    state.counters["triangles"] = double(method.BuildStats().triangles);
    // Every patch is in view and covers pixels: the map must name all of them.
    if (method.BuildStats().instancesInView != std::size_t(n))
        Fail(state, std::to_string(method.BuildStats().instancesInView) + " of " +
                        std::to_string(n) + " patches in view");
    std::vector<bool> seen(n + 1, false);
    for (std::uint32_t id : method.Map().ids)
        if (id <= std::uint32_t(n)) seen[id] = true;
    int covered = 0;
    for (int k = 1; k <= n; ++k) covered += seen[k];
    if (covered != n)
        Fail(state, std::to_string(covered) + " of " + std::to_string(n) + " patches in the map");
}
BENCHMARK(BM_SeedMapBuild)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    try {
        benchmark::RunSpecifiedBenchmarks();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nsc_micro_bench: %s\n", e.what());
        return 1;
    }
    benchmark::Shutdown();
    if (g_failures) std::fprintf(stderr, "nsc_micro_bench: %d check(s) failed\n", g_failures);
    return g_failures ? 1 : 0;
}
