// nsc_methods_bench: camera-ray throughput of the NURBS methods on Newell's teapot (issue 6).
//
// A benchmark, not a test: it prints figures, it does not judge them. One run times camera rays
// at 512x512 (one ray per pixel centre) with seedmap, martin, clip and mesh, on one and two
// threads, and prints rays/s, NURBS hits/s per core (wall and thread-CPU based; the machine is
// shared, so CPU seconds are the steadier figure), the ratio seedmap/martin and 2-thread scaling.
// Plain methods (martin, clip, mesh) answer per instance, so they share one top-level BVH over
// the 32 patches' world boxes; the seed map answers per pixel. Counters are batched per thread
// (MethodParameters::batchCounters) and flushed once per thread, as a tile renderer would.
//
//   nsc_methods_bench [--size N] [--only NAME] [--methods A,B] [--threads T] [--clip-stride S]
//                     [--no-batch] [--repeat R] [--martin-c C] [--mesh-n N]
//                     [--scene FILE.nsc [-I DIR]...]
// --only/--threads run a single configuration; clip traces every S-th pixel in x and y
// (default 4) since it is the slow reference; its rates are per traced ray. --no-batch counts
// into the map per ray (the renderer's behaviour until it calls FlushCounters). Under callgrind,
// `valgrind --tool=callgrind --collect-atstart=no` collects the ray loops only (not the build).
// --scene reads a scene through the language front end instead of the built-in teapot and uses
// its camera and its top-level NURBS patches (those the renderer's camera method serves: unions
// that are not inverted only group), so the four example scenes can be compared (issue 6's
// seedmap/martin target; tests/bench/targets.sh). Every timing also prints one `RESULT key=value`
// line for scripts.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_TOGGLE_COLLECT
#endif

#include "lang/lang.h"
#include "renderer/accel/bvh.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/nurbs/test_support.h"

using namespace nsc;
using namespace nsc::render;

namespace {

double ThreadCpu() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// One cache line each: the per-thread results are incremented per ray, and two threads' results
// sharing a line would bounce it between the cores (false sharing) and distort the 2-thread figure.
struct alignas(64) Result {
    double wall = 0, cpu = 0;
    std::uint64_t rays = 0, hits = 0;
    MethodCounters counters;
};

struct Bench {
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    std::vector<math::Bounds3> worldBoxes;
    accel::Bvh top;
    scene::Camera camera;
    int size = 512;
    int repeat = 4;  ///< the image is traced this many times per timing (short runs are noisy)
    std::string label = "teapot";

    void Load() {
        surfaces = nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teapot.txt"));
        glm::dmat4 m(1.0);  // z-up to y-up
        m[1] = glm::dvec4(0, 0, 1, 0);
        m[2] = glm::dvec4(0, 1, 0, 0);
        std::vector<glm::dmat4> placement(surfaces.size(), m);
        std::vector<int> objectIndex(surfaces.size());
        for (std::size_t i = 0; i < surfaces.size(); ++i) objectIndex[i] = int(i);
        Place(placement, objectIndex);
        // The teapot (about 6.4 x 3.2 x 4) filling most of a square frame, from above the front.
        camera.location = {0.0, 5.0, -8.0};
        const glm::dvec3 at(0, 1.4, 0);
        camera.direction = glm::normalize(at - camera.location);
        const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), camera.direction));
        camera.right = 0.72 * right;
        camera.up = 0.72 * glm::normalize(glm::cross(camera.direction, right));
    }

    /// Reads a scene file: its camera and its top-level NURBS patches. Throws on errors.
    void LoadScene(const std::string& path, const std::vector<std::string>& includes) {
        lang::Options options;
        options.includePaths = includes;
        options.stdlibDir = NSC_SOURCE_STDLIB_DIR;
        options.imageWidth = options.imageHeight = size;
        std::string messages;
        lang::Result result = lang::EvaluateFile(path, options, [&](const lang::Diagnostic& d) {
            if (d.severity == lang::Diagnostic::Severity::Error) messages += d.text;
        });
        if (!result.scene)
            throw std::runtime_error(messages.empty() ? path + ": cannot read" : messages);
        const scene::Description& desc = *result.scene;
        camera = desc.camera;
        std::vector<std::pair<const scene::Object*, int>> top;
        for (std::size_t i = 0; i < desc.objects.size(); ++i) Flatten(desc.objects[i], int(i), top);
        std::vector<glm::dmat4> placement;
        std::vector<int> objectIndex;
        for (const auto& [o, index] : top) {
            try {
                surfaces.emplace_back(std::get<scene::NurbsPatch>(o->shape));
            } catch (const std::exception&) {
                continue;  // the renderer skips invalid patches too
            }
            placement.push_back(o->worldFromObject);
            objectIndex.push_back(index);
        }
        Place(placement, objectIndex);
        const std::size_t slash = path.find_last_of('/');
        label = path.substr(slash == std::string::npos ? 0 : slash + 1);
        if (label.size() > 4 && label.compare(label.size() - 4, 4, ".nsc") == 0)
            label.resize(label.size() - 4);
    }

    /// As the renderer decides what is top level (render/scene_geometry.cpp): a union that is
    /// not inverted only groups.
    static void Flatten(const scene::Object& o, int index,
                        std::vector<std::pair<const scene::Object*, int>>& out) {
        const auto* csg = std::get_if<scene::Csg>(&o.shape);
        if (csg && csg->op == scene::Csg::Op::Union && !o.inverse) {
            for (const auto& c : csg->children) Flatten(c, index, out);
        } else if (std::holds_alternative<scene::NurbsPatch>(o.shape)) {
            out.push_back({&o, index});
        }
    }

    /// Instances of `surfaces` (complete: pointers into it are taken) and the top-level BVH.
    void Place(const std::vector<glm::dmat4>& placement, const std::vector<int>& objectIndex) {
        for (std::size_t i = 0; i < surfaces.size(); ++i) {
            const glm::dmat4& m = placement[i];
            NurbsInstance in;
            in.surface = &surfaces[i];
            in.worldFromObject = m;
            in.objectFromWorld = glm::inverse(m);
            in.objectIndex = objectIndex[i];
            in.instanceIndex = int(i);
            instances.push_back(in);
            const nurbs::Bounds3 b = surfaces[i].HullBounds();
            math::Bounds3 w;
            for (int c = 0; c < 8; ++c)
                w.Extend(
                    glm::dvec3(m * glm::dvec4((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y,
                                              (c & 4) ? b.hi.z : b.lo.z, 1.0)));
            worldBoxes.push_back(w);
        }
        top.Build(worldBoxes, 1);
    }

    Result Run(const NurbsMethod& method, int threads, int stride) const {
        const CameraProjection proj(camera);
        const auto* cam = dynamic_cast<const CameraNurbsMethod*>(&method);
        std::atomic<int> nextRow{0};
        std::vector<Result> per(threads);
        auto work = [&](int id) {
            Result& r = per[id];
            const double c0 = ThreadCpu();
            for (;;) {
                const int row = nextRow.fetch_add(stride);
                if (row >= size * repeat) break;
                const int y = row % size;
                for (int x = 0; x < size; x += stride) {
                    const double px = x + 0.5, py = y + 0.5;
                    const WorldRay ray = proj.RayThrough(px, py, size, size);
                    ++r.rays;
                    NurbsHit h;
                    bool found = false;
                    if (cam) {
                        int inst = -1;
                        found = cam->IntersectCamera(px, py, ray, 1e-9, HUGE_VAL, &inst, &h,
                                                     r.counters);
                    } else {
                        double tMax = HUGE_VAL;
                        found = top.Traverse(math::Ray{ray.origin, ray.direction}, 1e-9, tMax,
                                             [&](std::uint32_t i, double& tFar) {
                                                 NurbsHit hh;
                                                 if (!method.Intersect(instances[i], ray, 1e-9,
                                                                       tFar, &hh, r.counters))
                                                     return false;
                                                 tFar = hh.t;
                                                 h = hh;
                                                 return true;
                                             });
                    }
                    r.hits += found;
                }
            }
            method.FlushCounters(r.counters);
            r.cpu = ThreadCpu() - c0;
        };
        const auto t0 = std::chrono::steady_clock::now();
        if (threads == 1) {
            work(0);
        } else {
            std::vector<std::thread> pool;
            for (int i = 0; i < threads; ++i) pool.emplace_back(work, i);
            for (auto& t : pool) t.join();
        }
        Result total;
        total.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const Result& r : per) {
            total.rays += r.rays, total.hits += r.hits, total.cpu += r.cpu;
            for (const auto& [k, v] : r.counters) total.counters[k] += v;
        }
        return total;
    }
};

scene::NurbsMethod KindOf(const std::string& n) {
    return scene::NurbsMethodNamed(n);
}

}  // namespace

int main(int argc, char** argv) {
    Bench bench;
    std::string only, scenePath, methodList;
    std::vector<std::string> includes;
    int onlyThreads = 0, clipStride = 4;
    MethodParameters params;
    params.batchCounters = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--size")
            bench.size = std::max(8, std::atoi(next()));
        else if (a == "--only")
            only = next();
        else if (a == "--methods")
            methodList = std::string(",") + next() + ",";
        else if (a == "--scene")
            scenePath = next();
        else if (a == "-I")
            includes.push_back(next());
        else if (a == "--threads")
            onlyThreads = std::max(1, std::atoi(next()));
        else if (a == "--clip-stride")
            clipStride = std::max(1, std::atoi(next()));
        else if (a == "--martin-c")
            params.martinFlatness = std::atof(next());
        else if (a == "--repeat")
            bench.repeat = std::max(1, std::atoi(next()));
        else if (a == "--no-batch")
            params.batchCounters = false;
        else if (a == "--mesh-n")
            params.meshSegmentsPerSpan = std::max(1, std::atoi(next()));
        else {
            std::fprintf(
                stderr,
                "usage: %s [--size N] [--only seedmap|martin|clip|mesh] [--threads T] "
                "[--methods A,B] [--clip-stride S] [--martin-c C] [--mesh-n N] [--no-batch] "
                "[--repeat R] [--scene FILE.nsc [-I DIR]...]\n",
                argv[0]);
            return 2;
        }
    }
    try {
        if (scenePath.empty())
            bench.Load();
        else
            bench.LoadScene(scenePath, includes);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "nsc_methods_bench: %s\n", e.what());
        return 1;
    }
    std::printf(
        "%s, %d patches, %dx%d camera rays, one per pixel, image traced %d times per "
        "timing; hardware threads %u\n",
        bench.label.c_str(), int(bench.instances.size()), bench.size, bench.size, bench.repeat,
        std::thread::hardware_concurrency());
    std::printf(
        "martin C = %g, mesh N = %d per span; clip every %d-th pixel in x and y; counters %s\n",
        params.martinFlatness, params.meshSegmentsPerSpan, clipStride,
        params.batchCounters ? "batched per thread" : "per ray into the map");
    std::printf("%-8s %3s %9s %9s %9s %9s %11s %13s %13s\n", "method", "thr", "build s", "wall s",
                "cpu s", "rays", "nurbs hits", "hits/s/core", "hits/cpu-s");
    const char* names[] = {"seedmap", "martin", "clip", "mesh"};
    double wall1[4] = {}, wall2[4] = {}, cpu1[4] = {}, cpu2[4] = {};
    for (int m = 0; m < 4; ++m) {
        if (!only.empty() && only != names[m]) continue;
        if (!methodList.empty() &&
            methodList.find(std::string(",") + names[m] + ",") == std::string::npos)
            continue;
        auto method =
            CreateNurbsMethod(KindOf(names[m]), std::string(names[m]) == "seedmap", params);
        if (!method) {
            std::printf("%-8s unavailable\n", names[m]);
            continue;
        }
        const auto b0 = std::chrono::steady_clock::now();
        method->Build(bench.instances);
        if (auto* cam = dynamic_cast<CameraNurbsMethod*>(method.get()))
            cam->BuildForCamera(bench.camera, bench.size, bench.size);
        const double build =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
        // The seed map's one-time OpenGL start-up (library load, context), part of `build`.
        std::map<std::string, double> timings;
        method->ReportTimings(timings);
        const double glOnce = timings["seedmap.gl_load"] + timings["seedmap.gl_context"];
        if (!method->Warning().empty()) std::printf("  warning: %s\n", method->Warning().c_str());
        const int stride = std::string(names[m]) == "clip" ? clipStride : 1;
        for (int threads : {1, 2}) {
            if (onlyThreads && threads != onlyThreads) continue;
            CALLGRIND_TOGGLE_COLLECT;
            const Result r = bench.Run(*method, threads, stride);
            CALLGRIND_TOGGLE_COLLECT;
            (threads == 1 ? wall1 : wall2)[m] = r.wall / std::max<std::uint64_t>(r.rays, 1);
            (threads == 1 ? cpu1 : cpu2)[m] = r.cpu / std::max<std::uint64_t>(r.rays, 1);
            std::printf("%-8s %3d %9.3f %9.3f %9.3f %9llu %11llu %13.3g %13.3g\n", names[m],
                        threads, build, r.wall, r.cpu, (unsigned long long)r.rays,
                        (unsigned long long)r.hits, r.hits / r.wall / threads, r.hits / r.cpu);
            std::printf(
                "RESULT scene=%s method=%s threads=%d patches=%d size=%d repeat=%d build_s=%.6f "
                "gl_once_s=%.6f wall_s=%.6f cpu_s=%.6f rays=%llu hits=%llu\n",
                bench.label.c_str(), names[m], threads, int(bench.instances.size()), bench.size,
                bench.repeat, build, glOnce, r.wall, r.cpu, (unsigned long long)r.rays,
                (unsigned long long)r.hits);
            if (threads == 1 || onlyThreads) {
                std::printf("          counters:");
                for (const auto& [k, v] : r.counters)
                    std::printf(" %s=%llu", k.c_str(), (unsigned long long)v);
                std::printf("\n");
            }
        }
    }
    auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    std::printf("\nper-ray time ratios (same run):\n");
    std::printf(
        "  seedmap/martin, 1 thread: wall %.3f  cpu %.3f   (target <= 0.5; paper 0.79-0.87)\n",
        ratio(wall1[0], wall1[1]), ratio(cpu1[0], cpu1[1]));
    if (wall2[0] > 0 && wall2[1] > 0)
        std::printf("  seedmap/martin, 2 threads: wall %.3f  cpu %.3f\n", ratio(wall2[0], wall2[1]),
                    ratio(cpu2[0], cpu2[1]));
    if (wall1[0] > 0 && (wall1[2] > 0 || wall1[3] > 0))
        std::printf("  seedmap/clip, 1 thread: wall %.4f   seedmap/mesh: wall %.3f\n",
                    ratio(wall1[0], wall1[2]), ratio(wall1[0], wall1[3]));
    std::printf("2-thread scaling (wall rays/s, 2 threads / 1 thread; target >= 1.8):\n");
    for (int m = 0; m < 4; ++m)
        if (wall1[m] > 0 && wall2[m] > 0)
            std::printf("  %-8s %.2f\n", names[m], wall1[m] / wall2[m]);
    return 0;
}
