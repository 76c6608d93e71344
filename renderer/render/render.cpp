// Render(): plans the frame, builds the scene geometry, then traces tiles on worker threads.
//
// Tiles are handed out by an atomic counter (dynamic load balancing), but every pixel is
// computed from its own coordinates and its own seeded Rng, and written to its own slot, so
// the image is bit-identical for any thread count. Counters are summed per thread and merged
// after the join (sums do not depend on order). With more than one thread the seed map, a
// serial fixed cost, is built while the other threads trace what no camera-ray NURBS can
// reach (SceneGeometry::OutsideCameraNurbs): the tiles outside every patch's screen coverage,
// handed out first, then the uncovered pixels of the other tiles.
#include "renderer/render/render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <time.h>

#include <glm/common.hpp>
#include <glm/exponential.hpp>

#include "renderer/cameras/camera.h"
#include "renderer/cameras/focal_blur.h"
#include "renderer/math/rng.h"
#include "renderer/parallel/parallel.h"
#include "renderer/render/antialias.h"
#include "renderer/render/image_light.h"
#include "renderer/render/integrator.h"
#include "renderer/render/resident_memory.h"
#include "renderer/render/sampler.h"
#include "renderer/render/scene_geometry.h"

namespace nsc::render {

namespace {

constexpr int kTileSize = 16;
constexpr int kAovCount = static_cast<int>(Aov::Count);

double Seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// CPU time of the calling thread: unlike wall time, not inflated when a loaded machine
/// deschedules the thread.
double ThreadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// What the options and the scene settle before anything is built.
struct RenderPlan {
    int width = 0, height = 0;
    scene::NurbsMethod cameraKind{}, secondaryKind{};
    int tileSize = kTileSize;
    int tilesX = 0, tilesY = 0, tileCount = 0;
    int threads = 1;
    int spp = 1;
    bool antialias = false;  ///< POV-Ray's adaptive anti-aliasing instead of spp
    ImageRegion region;      ///< the pixels traced: the whole frame unless Options::region
};

RenderPlan MakePlan(const scene::Description& scene, const Options& options) {
    RenderPlan plan;
    plan.width = std::max(0, options.width);
    plan.height = std::max(0, options.height);
    plan.cameraKind = ChooseMethod(options.cameraMethod, scene.settings.nurbsMethod);
    plan.secondaryKind = ChooseMethod(options.secondaryMethod, scene.settings.secondaryMethod);
    // Anti-aliasing's method 1 decides per POV-Ray block: a tile per block walks each once.
    if (options.antialias.method == 1) plan.tileSize = AntialiasedTile::kBlockSize;
    plan.tilesX = (plan.width + plan.tileSize - 1) / plan.tileSize;
    plan.tilesY = (plan.height + plan.tileSize - 1) / plan.tileSize;
    plan.tileCount = plan.tilesX * plan.tilesY;
    plan.region = {0, 0, plan.width, plan.height};
    if (options.region) {
        plan.region.x0 = std::clamp(options.region->x0, 0, plan.width);
        plan.region.y0 = std::clamp(options.region->y0, 0, plan.height);
        plan.region.x1 = std::clamp(options.region->x1, plan.region.x0, plan.width);
        plan.region.y1 = std::clamp(options.region->y1, plan.region.y0, plan.height);
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = options.threads > 0 ? options.threads : cores;
    // More threads than four per core only add stacks and contention (with --threads 1024,
    // glibc ran out of room for their thread-local data and aborted); the image is the same.
    plan.threads = std::max(1, std::min({threads, 4 * cores, std::max(1, plan.tileCount)}));
    plan.antialias = options.antialias.Enabled();
    plan.spp = options.StratifiedSamples();
    return plan;
}

// The frame (RGBA floats, the AOV channels) and what the writers make of it (8-bit rows and
// their deflated strips) are asked of the memory budget before any is allocated. The size
// is the command line's: the error has no place in the scene.
void CheckFrameMemory(const RenderPlan& plan, const Options& options) {
    if (options.maxMemoryBytes <= 0) return;
    const double pixels =
        double(plan.region.x1 - plan.region.x0) * (plan.region.y1 - plan.region.y0);
    const double bytesPerPixel =
        4 * sizeof(float) + 4 + (options.wantAovs ? 12 * sizeof(float) : 0);
    const double need = pixels * bytesPerPixel;
    const double resident = double(ProcessResidentBytes());
    // Over the budget already, the scene is why (the evaluator and the build check it): the
    // frame is named only when it is what crosses the budget.
    if (resident > double(options.maxMemoryBytes) ||
        resident + need <= double(options.maxMemoryBytes))
        return;
    RenderError e;
    e.overBudget = true;
    e.message = "an image of " + std::to_string(plan.region.x1 - plan.region.x0) + " x " +
                std::to_string(plan.region.y1 - plan.region.y0) + " needs about " +
                FormatMiB(need) + " with " + FormatMiB(resident) +
                " in use: over the memory budget of " + FormatMiB(double(options.maxMemoryBytes)) +
                " (--max-memory)";
    throw e;
}

/// Builds the geometry (deferring the camera map when other threads can trace meanwhile) and
/// allocates the frame: the region's pixels only, so a farm's tile needs the memory of its
/// part. The frame's memory (4 MB at 512x512) is zero-filled page by page as it is first
/// touched: with a second thread that happens beside the build, not before it.
void BuildGeometryAndFrame(const scene::Description& scene, const Options& options,
                           const RenderPlan& plan, SceneGeometry& geometry, Image& image,
                           std::map<std::string, std::uint64_t>& buildCounters) {
    CheckFrameMemory(plan, options);
    image.width = plan.region.x1 - plan.region.x0;
    image.height = plan.region.y1 - plan.region.y0;
    image.originX = plan.region.x0;
    image.originY = plan.region.y0;
    parallel::RunBeside(
        plan.threads > 1,
        [&] { image.rgba.assign(static_cast<size_t>(image.width) * image.height * 4, 0.0f); },
        [&] {
            geometry.SetMemoryBudget(options.maxMemoryBytes);
            geometry.SetCameraSamplesPerPixel(plan.spp);
            if (plan.width > 0 && plan.height > 0)
                geometry.Build(scene, plan.cameraKind, plan.secondaryKind, plan.width, plan.height,
                               buildCounters, options.methodParameters,
                               // Anti-aliasing traces beyond each pixel (its neighbours'
                               // first samples): no pixel is known to be free of the map.
                               /*deferCameraMap=*/plan.threads > 1 && !plan.antialias);
        });
}

/// The pixel-hit (the whole frame's) and AOV (the image's) outputs, zeroed, as the options ask
/// for them.
void AllocateInspectionOutputs(const Options& options, const RenderPlan& plan, Image& image) {
    if (options.pixelHits)
        options.pixelHits->assign(static_cast<size_t>(plan.width) * plan.height, PixelHit{});
    if (options.wantAovs)
        for (const char* name : kAovNames)
            image.aovs.emplace_back(
                name, std::vector<float>(static_cast<size_t>(image.width) * image.height, 0.0f));
}

/// One unit of tracing: a tile, or one part of it while the camera map is being built.
struct Job {
    enum class Part : std::uint8_t { Whole, OutsidePixels, InsidePixels };
    int tile = 0;
    Part part = Part::Whole;
};

/// The jobs in the order they are handed out. Jobs before `freeJobs` need no camera map.
struct JobOrder {
    std::vector<Job> jobs;
    int freeTiles = 0;  ///< tiles outside every camera NURBS' screen coverage
    int freeJobs = 0;
};

struct TileRect {
    int x0, y0, x1, y1;
};

// The tile's pixels within the plan's region (empty for a tile outside it).
TileRect RectOf(const RenderPlan& plan, int tile) {
    const int x0 = (tile % plan.tilesX) * plan.tileSize, y0 = (tile / plan.tilesX) * plan.tileSize;
    const ImageRegion& g = plan.region;
    const int cx0 = std::clamp(x0, g.x0, g.x1), cy0 = std::clamp(y0, g.y0, g.y1);
    return {cx0, cy0, std::clamp(x0 + plan.tileSize, cx0, g.x1),
            std::clamp(y0 + plan.tileSize, cy0, g.y1)};
}

// The tiles outside every camera NURBS' screen coverage first (they need no seed map), then
// the others, each group in raster order. While the map is being built (deferred) the others
// come in two parts: first their uncovered pixels, which other threads can trace meanwhile,
// then the rest. A pixel's colour does not depend on which job traces it, so neither does the
// image.
JobOrder OrderJobs(const RenderPlan& plan, const SceneGeometry& geometry, bool deferred) {
    JobOrder order;
    order.jobs.reserve(std::size_t(plan.tileCount) * (deferred ? 2 : 1));
    std::vector<int> inside;
    for (int t = 0; t < plan.tileCount; ++t) {
        const TileRect r = RectOf(plan, t);
        if (r.x0 == r.x1 || r.y0 == r.y1) continue;  // outside the region
        // With its far edges: a jittered sample offset may round up to 1 (PixelOutsideCameraNurbs).
        if (geometry.RegionOutsideCameraNurbs(r.x0, r.y0, r.x1 + 0.5, r.y1 + 0.5))
            order.jobs.push_back({t, Job::Part::Whole});
        else
            inside.push_back(t);
    }
    order.freeTiles = static_cast<int>(order.jobs.size());
    if (deferred) {
        for (int t : inside) {
            const TileRect r = RectOf(plan, t);
            bool any = false;
            for (int y = r.y0; y < r.y1 && !any; ++y)
                for (int x = r.x0; x < r.x1 && !any; ++x)
                    any = geometry.PixelOutsideCameraNurbs(x, y);
            if (any) order.jobs.push_back({t, Job::Part::OutsidePixels});
        }
    }
    order.freeJobs = static_cast<int>(order.jobs.size());
    for (int t : inside)
        order.jobs.push_back({t, deferred ? Job::Part::InsidePixels : Job::Part::Whole});
    return order;
}

// One cache line each: the ray counters are incremented per ray, and adjacent workers' results
// sharing a line would bounce it between the cores (false sharing).
struct alignas(64) WorkerResult {
    RayCounters rays;
    MethodCounters methods;
    double pixelHitSeconds = 0;  ///< thread CPU time of the pixel-centre hit pass (AOVs, pixelHits)
    std::uint64_t nonFinitePixels = 0;
    AaCounters antialias;
    std::exception_ptr error;
};

/// What every job reads and the frame every job writes (each pixel its own slots).
class TileTracer {
  public:
    TileTracer(const scene::Description& scene, const Options& options, const RenderPlan& plan,
               const SceneGeometry& geometry, Image& image)
        : scene_(scene),
          options_(options),
          plan_(plan),
          geometry_(geometry),
          image_(image),
          integrator_(geometry, scene),
          rays_(scene.camera, plan.width, plan.height) {
        if (rays_.FocalBlur()) blur_.emplace(scene.camera);
        // POV-Ray compares colours decoded from the scene's working gamma.
        antialias_ = options.antialias;
        const scene::Settings& set = scene.settings;
        antialias_.workingGamma = set.legacyGamma ? 1.0 : set.assumedGamma;
        if (options.wantAovs)
            for (int i = 0; i < kAovCount; ++i) aov_[i] = image.aovs[i].second.data();
    }

    void Trace(const Job& job, WorkerResult& out) const {
        const TileRect r = RectOf(plan_, job.tile);
        if (options_.wantAovs || options_.pixelHits) {
            // A pass of its own over the tile, timed in thread CPU time (two clock reads per
            // tile): `nsc bench` reports it as the camera rays' cost.
            const double hitStart = ThreadCpuSeconds();
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x)
                    if (Mine(job, x, y)) RecordCentreHit(x, y);
            out.pixelHitSeconds += ThreadCpuSeconds() - hitStart;
        }
        if (plan_.antialias) {
            TraceAntialiased(r, out);
            return;
        }
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x)
                if (Mine(job, x, y)) EvaluatePixel(x, y, out);
    }

  private:
    // Whether `job` traces pixel (x, y).
    bool Mine(const Job& job, int x, int y) const {
        return job.part == Job::Part::Whole ||
               geometry_.PixelOutsideCameraNurbs(x, y) == (job.part == Job::Part::OutsidePixels);
    }

    // The AOVs and pixel hits: what the ray through the pixel centre hits.
    void RecordCentreHit(int x, int y) const {
        const size_t idx = static_cast<size_t>(y) * plan_.width + x;
        const size_t own = ImageIndex(x, y);
        const double cx = x + 0.5, cy = y + 0.5;
        math::Ray ray;
        shapes::SurfaceHit h;
        const bool hit = rays_.Ray(cx, cy, &ray) && integrator_.PrimaryHit(ray, cx, cy, &h);
        if (options_.pixelHits && hit) {
            PixelHit& ph = (*options_.pixelHits)[idx];
            ph.t = h.t;
            ph.point = h.p;
            ph.shadingNormal = h.ns;
            ph.objectIndex = h.objectIndex;
            ph.uv = h.uv;
            ph.iterations = h.iterations;
            ph.method = h.method;
        }
        if (!options_.wantAovs) return;
        if (!hit) {
            for (int i = 0; i < kAovCount; ++i) aov_[i][own] = 0.0f;
            aov_[static_cast<int>(Aov::ObjectId)][own] = -1.0f;  // a miss
            return;
        }
        const float v[kAovCount] = {
            float(h.t),    float(h.p.x),  float(h.p.y),        float(h.p.z),
            float(h.ns.x), float(h.ns.y), float(h.ns.z),       float(h.objectIndex),
            float(h.uv.x), float(h.uv.y), float(h.iterations), float(static_cast<int>(h.method))};
        for (int i = 0; i < kAovCount; ++i) aov_[i][own] = v[i];
    }

    // Frame pixel (x, y)'s slot in the image, which holds the plan's region only.
    size_t ImageIndex(int x, int y) const {
        return static_cast<size_t>(y - plan_.region.y0) * (plan_.region.x1 - plan_.region.x0) +
               static_cast<size_t>(x - plan_.region.x0);
    }

    // The pixel's samples, averaged, into the frame. Hot: it is inlined into Trace's loop, and
    // every value the sample loop reads is a local, not a member that the calls inside it could
    // (for all the compiler knows) change; as a call it cost some 30 instructions a pixel.
    [[gnu::always_inline]] void EvaluatePixel(int x, int y, WorkerResult& out) const {
        const int spp = plan_.spp;
        math::Rng rng(
            math::Rng::Hash(static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(y)));
        Rgb sum(0.0);
        double alpha = 0.0;
        PixelSampler sampler(spp, rng);
        for (int s = 0; s < spp; ++s) {
            glm::dvec2 offset = sampler.Offset(s);
            double px = x + offset.x, py = y + offset.y;
            if (blur_) {
                const glm::dvec4 c = FocalBlurSample(
                    *blur_, px, py, x, y, s,
                    [&](double qx, double qy, const glm::dvec2& lens, glm::dvec4* rgba) {
                        return TraceCameraSample(qx, qy, &lens, rgba, out);
                    });
                sum += Rgb(c.x, c.y, c.z);
                alpha += c.w;
                continue;
            }
            // Where the camera has no ray (outside a fisheye's circle) the sample is
            // transparent black, as POV-Ray leaves it.
            math::Ray ray;
            if (!rays_.Ray(px, py, &ray)) continue;
            PrimaryResult r = integrator_.TracePrimary(ray, px, py, out.rays);
            sum += r.color;
            alpha += r.alpha;
        }
        StorePixel(x, y, sum / double(spp), alpha / spp, out);
    }

    // A tile with anti-aliasing (the camera map is built before any tile: every job is whole).
    void TraceAntialiased(const TileRect& r, WorkerResult& out) const {
        const AaSampleFn sample = [&](double px, double py, int stream) {
            return CameraSample(px, py, stream, out);
        };
        AntialiasedTile tile(antialias_, plan_.width, plan_.height, r.x0, r.y0, r.x1, r.y1, sample,
                             out.antialias);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                const AaSample s = tile.Pixel(x, y);
                StorePixel(x, y, s.color, s.alpha, out);
            }
    }

    // One anti-aliasing sample at image position (px, py); with focal blur, the blur's samples
    // for that position, seeded by its pixel and `stream`.
    AaSample CameraSample(double px, double py, int stream, WorkerResult& out) const {
        if (blur_) {
            const glm::dvec4 c = FocalBlurSample(
                *blur_, px, py, int(std::floor(px)), int(std::floor(py)), stream,
                [&](double qx, double qy, const glm::dvec2& lens, glm::dvec4* rgba) {
                    return TraceCameraSample(qx, qy, &lens, rgba, out);
                });
            return {Rgb(c.x, c.y, c.z), c.w};
        }
        math::Ray ray;
        if (!rays_.Ray(px, py, &ray)) return {};
        const PrimaryResult r = integrator_.TracePrimary(ray, px, py, out.rays);
        return {r.color, r.alpha};
    }

    // The pixel's mean colour and alpha, through the image light settings, into the frame.
    [[gnu::always_inline]] void StorePixel(int x, int y, Rgb sum, double alpha,
                                           WorkerResult& out) const {
        sum = ImageLight(sum, scene_.settings);
        // An image never holds NaN or infinity: such a pixel (colours or finish values large
        // enough to overflow the shading) is black and counted.
        constexpr double kFloatMax = 3.4e38;  // the frame holds floats
        if (!(std::abs(sum.x) <= kFloatMax && std::abs(sum.y) <= kFloatMax &&
              std::abs(sum.z) <= kFloatMax && std::isfinite(alpha))) {
            sum = Rgb(0.0);
            alpha = 0;
            ++out.nonFinitePixels;
        }
        float* px4 = &image_.rgba[ImageIndex(x, y) * 4];
        px4[0] = static_cast<float>(sum.x);
        px4[1] = static_cast<float>(sum.y);
        px4[2] = static_cast<float>(sum.z);
        px4[3] = static_cast<float>(alpha);
    }

    // One focal-blur ray: false where the camera has none.
    bool TraceCameraSample(double px, double py, const glm::dvec2* lens, glm::dvec4* rgba,
                           WorkerResult& out) const {
        math::Ray ray;
        if (!rays_.Ray(px, py, lens, &ray)) return false;
        const PrimaryResult r = integrator_.TracePrimary(ray, px, py, out.rays);
        *rgba = glm::dvec4(r.color, r.alpha);
        return true;
    }

    const scene::Description& scene_;
    const Options& options_;
    const RenderPlan& plan_;
    const SceneGeometry& geometry_;
    Image& image_;
    Integrator integrator_;
    CameraRays rays_;
    std::optional<FocalBlurPattern> blur_;  ///< with focal blur
    AntialiasOptions antialias_;            ///< the options', in the scene's working gamma
    float* aov_[kAovCount] = {};
};

/// Hands the jobs out to the workers; holds back those that need the camera map until it is
/// built.
class JobQueue {
  public:
    JobQueue(const JobOrder& order, bool mapPending) : order_(order), mapReady_(!mapPending) {}

    /// The next job's slot, or -1 when there is none (or the work was stopped).
    int Take() {
        const int slot = next_.fetch_add(1);
        if (slot >= Count()) return -1;
        if (slot >= order_.freeJobs) WaitForMap();
        return stopped_.load() ? -1 : slot;
    }
    const Job& operator[](int slot) const { return order_.jobs[static_cast<size_t>(slot)]; }
    int Count() const { return static_cast<int>(order_.jobs.size()); }
    /// The count of jobs finished, this one included.
    int Finished() { return done_.fetch_add(1) + 1; }
    /// No further jobs are handed out (a worker failed).
    void Drain() { next_.store(Count()); }
    /// The map was built (or failed: `failed` stops every worker that waits for it).
    void MapDone(bool failed) {
        if (failed) {
            stopped_.store(true);
            Drain();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            mapReady_.store(true, std::memory_order_release);
        }
        ready_.notify_all();
    }

  private:
    void WaitForMap() {
        if (mapReady_.load(std::memory_order_acquire)) return;
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [&] { return mapReady_.load(std::memory_order_acquire); });
    }

    const JobOrder& order_;
    std::atomic<int> next_{0}, done_{0};
    std::atomic<bool> mapReady_, stopped_{false};
    std::mutex mutex_;
    std::condition_variable ready_;
};

/// Runs the workers until the queue is empty; with the map deferred, this thread builds it
/// first while the others trace the jobs that need none. Returns the map's build time.
double RunWorkers(const RenderPlan& plan, const Options& options, SceneGeometry& geometry,
                  const TileTracer& tracer, JobQueue& queue, bool deferred,
                  std::vector<WorkerResult>& results) {
    std::mutex progressMutex;
    auto worker = [&](int id) {
        WorkerResult& out = results[static_cast<size_t>(id)];
        shapes::CounterScope scope(&out.methods);
        try {
            for (int slot; (slot = queue.Take()) >= 0;) {
                tracer.Trace(queue[slot], out);
                geometry.FlushMethodCounters(out.methods);
                const int done = queue.Finished();
                if (options.progress) {
                    std::lock_guard<std::mutex> lock(progressMutex);
                    options.progress(static_cast<double>(done) / queue.Count());
                }
            }
        } catch (...) {
            geometry.FlushMethodCounters(out.methods);
            out.error = std::current_exception();
            queue.Drain();  // stop the other workers early
        }
    };
    double mapSeconds = 0;
    std::exception_ptr mapError;
    auto buildMap = [&] {
        if (!deferred) return;
        const auto mapStart = std::chrono::steady_clock::now();
        try {
            geometry.BuildCameraMap();
        } catch (...) {
            mapError = std::current_exception();
        }
        mapSeconds = Seconds(mapStart);
        queue.MapDone(mapError != nullptr);
    };
    parallel::RunWorkers(plan.threads, worker, buildMap);
    if (mapError) std::rethrow_exception(mapError);
    for (const auto& r : results)
        if (r.error) std::rethrow_exception(r.error);
    return mapSeconds;
}

void FillStats(const RenderPlan& plan, const Options& options, const SceneGeometry& geometry,
               const JobOrder& order, const std::vector<WorkerResult>& results,
               const std::map<std::string, std::uint64_t>& buildCounters, bool deferred,
               double buildSeconds, double overlappedBuild, double renderSeconds, Stats& stats) {
    // Deferred, the map's build overlapped the tracing: it counts in both phases, and
    // render.overlapped_build says how long it ran beside the tracing.
    stats.buildSeconds = buildSeconds + overlappedBuild;
    stats.renderSeconds = renderSeconds;
    if (deferred) stats.timings["render.overlapped_build"] = overlappedBuild;
    std::uint64_t nonFinite = 0;
    double hitSeconds = 0;  // thread CPU time summed over the threads
    for (const auto& r : results) {
        stats.cameraRays += r.rays.camera;
        stats.shadowRays += r.rays.shadow;
        stats.reflectionRays += r.rays.reflection;
        stats.refractionRays += r.rays.refraction;
        for (const auto& [k, v] : r.methods) stats.counters[k] += v;
        nonFinite += r.nonFinitePixels;
        if (plan.antialias) {
            stats.counters["aa.supersampled_pixels"] += r.antialias.supersampledPixels;
            stats.counters["aa.samples"] += r.antialias.samples;
        }
        hitSeconds += r.pixelHitSeconds;
    }
    for (const auto& [k, v] : buildCounters) stats.counters[k] += v;
    stats.counters["render.primitives"] = geometry.PrimitiveCount();
    stats.counters["render.unbounded_primitives"] = geometry.UnboundedCount();
    stats.counters["render.nurbs_instances"] = geometry.NurbsCount();
    stats.counters["render.bvh_nodes"] = geometry.Bvh().Nodes().size();
    stats.counters["render.threads"] = static_cast<std::uint64_t>(plan.threads);
    stats.counters["render.samples_per_pixel"] = static_cast<std::uint64_t>(plan.spp);
    stats.counters["render.tiles"] = static_cast<std::uint64_t>(plan.tileCount);
    stats.counters["render.tiles_outside_camera_nurbs"] =
        static_cast<std::uint64_t>(order.freeTiles);
    for (const auto& [k, v] : geometry.BuildTimings()) stats.timings[k] = v;
    if (options.wantAovs || options.pixelHits) stats.timings["render.pixel_hits_cpu"] = hitSeconds;
    stats.cameraMethod = geometry.CameraMethodDescription();
    stats.warnings = geometry.Warnings();
    for (std::string& w : geometry.AfterRenderWarnings()) stats.warnings.push_back(std::move(w));
    if (nonFinite > 0) {
        stats.counters["render.nonfinite_pixels"] = nonFinite;
        stats.warnings.push_back(std::to_string(nonFinite) +
                                 " pixels had no finite colour (a colour, light or finish "
                                 "value too large for the shading) and are black");
    }
}

}  // namespace

Image Render(const scene::Description& scene, const Options& options, Stats* stats) {
    const auto buildStart = std::chrono::steady_clock::now();
    const RenderPlan plan = MakePlan(scene, options);
    Image image;
    std::map<std::string, std::uint64_t> buildCounters;
    SceneGeometry geometry;
    BuildGeometryAndFrame(scene, options, plan, geometry, image, buildCounters);
    const double buildSeconds = Seconds(buildStart);
    const bool deferred = geometry.CameraMapPending();
    AllocateInspectionOutputs(options, plan, image);

    const auto renderStart = std::chrono::steady_clock::now();
    const TileTracer tracer(scene, options, plan, geometry, image);
    const JobOrder order = OrderJobs(plan, geometry, deferred);
    JobQueue queue(order, deferred);
    std::vector<WorkerResult> results(static_cast<size_t>(plan.threads));
    const double overlappedBuild =
        RunWorkers(plan, options, geometry, tracer, queue, deferred, results);
    if (options.progress && order.jobs.empty()) options.progress(1.0);
    if (stats)
        FillStats(plan, options, geometry, order, results, buildCounters, deferred, buildSeconds,
                  overlappedBuild, Seconds(renderStart), *stats);
    return image;
}

}  // namespace nsc::render
