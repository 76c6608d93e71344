#include "renderer/methods/seedmap/seedmap_method.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/common.hpp>

#include "renderer/methods/counter_batch.h"
#include "renderer/methods/newton_trace.h"
#include "renderer/methods/seedmap/gl_api.h"

namespace nsc::render {
namespace {

// Segments per knot span at least of a trimmed patch's seed tessellation (see AddToSeedMesh).
constexpr int kTrimmedPerSpan = 32;

double Since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Counter keys are built once: a std::string from a literal per increment would allocate.
enum CountIndex {
    kSeeds,
    kIterations,
    kHandovers,
    kClamps,
    kPerturbations,
    kFailures,
    kNeighbourSeeds,
    kSilhouetteMisses,
    kVerifications,
    kChecks,
    kBorderChecks,
    kFallbacks,
    kFallbackHits,
    kCountN
};
const std::string kCountNames[kCountN] = {
    "seedmap.seeds",           "seedmap.iterations",        "seedmap.handovers",
    "seedmap.clamps",          "seedmap.perturbations",     "seedmap.failures",
    "seedmap.neighbour_seeds", "seedmap.silhouette_misses", "seedmap.verifications",
    "seedmap.checks",          "seedmap.border_checks",     "seedmap.fallbacks",
    "seedmap.fallback_hits"};

// nsc probe's trace (newton_trace.h): only called when a trace is set.
void TraceSeed(NewtonTrace* tr, int px, int py, bool neighbour, int object, const float* p) {
    TraceEvent& ev = tr->Add(TraceKind::Seed);
    ev.pixelX = px, ev.pixelY = py, ev.neighbour = neighbour, ev.object = object;
    ev.u = p[0], ev.v = p[1], ev.t = p[2];
}

void TraceStop(NewtonTrace* tr, TraceEnd why, double u, double v, glm::dvec2 f) {
    TraceEvent& ev = tr->Add(TraceKind::End);
    ev.end = why, ev.u = u, ev.v = v, ev.f = f, ev.residual = glm::length(f);
}

// |cos| between the ray and the surface normal at a root (local (s, r) on the piece, e the
// projected net's evaluation there), in object space: n·d = 0 survives any affine map, so a
// grazing root is grazing in the world too. In the orthonormal frame (N1, N2, d̂) the partials
// are (G1', G2', G3' - F3·W') / W with G3 the net projected on d̂; G1 = G2 = 0 at the root.
double RootCosine(const RayPlanes& planes, const nurbs::BezierPatch& piece, double s, double r,
                  const ProjectedEval& e) {
    const int count = int(piece.points.size());
    const glm::dvec3 dh = planes.direction * std::sqrt(planes.invDirLength2);
    const double d3 = -glm::dot(dh, planes.origin);
    glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
    for (int k = 0; k < count; ++k) {
        const glm::dvec4& p = piece.points[k];
        net[k] = {dh.x * p.x + dh.y * p.y + dh.z * p.z + d3 * p.w, p.w};
    }
    const ProjectedEval z = EvaluateNetAny(net, piece.degreeU, piece.degreeV, s, r);
    const double w = z.g.y;
    if (!(std::abs(w) > 0)) return 0;
    const double f3 = z.g.x / w;
    const glm::dvec3 a(e.gs.x, e.gs.y, z.gs.x - f3 * z.gs.y),
        b(e.gr.x, e.gr.y, z.gr.x - f3 * z.gr.y);
    const glm::dvec3 n = glm::cross(a, b);  // the common factor 1/W² cancels
    const double len = glm::length(n);
    return len > 0 ? std::abs(n.z) / len : 0;
}

double MaxScale(const glm::dmat4& m) {
    return std::max({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                     glm::length(glm::dvec3(m[2]))});
}

nurbs::Bounds3 TransformBox(const nurbs::Bounds3& b, const glm::dmat4& m) {
    nurbs::Bounds3 out;
    if (b.Empty()) return out;
    for (int c = 0; c < 8; ++c) {
        glm::dvec3 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y,
                     (c & 4) ? b.hi.z : b.lo.z);
        out.Extend(glm::dvec3(m * glm::dvec4(p, 1.0)));
    }
    return out;
}

}  // namespace

SeedMapMethod::SeedMapMethod(SeedMapOptions options)
    : options_(options), clip_(options.clip, options.batchCounters) {}
SeedMapMethod::~SeedMapMethod() {
    TallyBatch<kCountN>::Discard(CounterKey());
}

void SeedMapMethod::Build(std::span<const NurbsInstance> instances) {
    clip_.Build(instances);
    // Filled in place: a 376-byte record copied per instance, and again per reallocation, was
    // most of this loop's time at 100,000 patches.
    instances_.clear();
    instances_.reserve(instances.size());
    nurbs::Bounds3 all;
    for (const NurbsInstance& inst : instances) {
        InstanceData& d = instances_.emplace_back();
        d.instance = inst;
        d.pieces = inst.surface ? clip_.Pieces(inst.surface) : nullptr;
        if (d.pieces) d.worldBounds = TransformBox(d.pieces->Bounds(), inst.worldFromObject);
        all.Extend(d.worldBounds);
    }
    sceneDiagonal_ = all.Empty() ? 1.0 : std::max(glm::length(all.Diagonal()), 1e-300);
    for (InstanceData& d : instances_) {
        if (d.worldBounds.Empty()) continue;  // stays empty: no ray enters it
        // Far above the rounding of a surface point mapped to the world (about 1e-16 of its
        // coordinates), far below any distance a ray's answer depends on.
        const glm::dvec3 grow =
            glm::dvec3(1e-9 * sceneDiagonal_) +
            1e-12 * glm::max(glm::abs(d.worldBounds.lo), glm::abs(d.worldBounds.hi));
        d.hitBounds.Extend(d.worldBounds.lo - grow);
        d.hitBounds.Extend(d.worldBounds.hi + grow);
    }
    BuildTouching();
}

void SeedMapMethod::BuildTouching() {
    // The instances whose boxes (widened by ForEachBorderNeighbour's margin) overlap each
    // instance's box: a point on instance k's edge lies in k's box, so only these can hold it. Sort
    // and sweep along x; a scan of all instances per edge was 64 % of a 10,000-patch render.
    const double margin = 1e-6 * sceneDiagonal_;
    const int n = int(instances_.size());
    touching_.assign(std::size_t(n), {});
    std::vector<int> order;
    for (int k = 0; k < n; ++k)
        if (instances_[k].pieces && !instances_[k].worldBounds.Empty()) order.push_back(k);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return instances_[a].worldBounds.lo.x < instances_[b].worldBounds.lo.x ||
               (instances_[a].worldBounds.lo.x == instances_[b].worldBounds.lo.x && a < b);
    });
    for (std::size_t i = 0; i < order.size(); ++i) {
        const nurbs::Bounds3& a = instances_[order[i]].worldBounds;
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const nurbs::Bounds3& b = instances_[order[j]].worldBounds;
            if (b.lo.x > a.hi.x + 2 * margin) break;
            if (b.lo.y > a.hi.y + 2 * margin || a.lo.y > b.hi.y + 2 * margin ||
                b.lo.z > a.hi.z + 2 * margin || a.lo.z > b.hi.z + 2 * margin)
                continue;
            touching_[std::size_t(order[i])].push_back(order[j]);
            touching_[std::size_t(order[j])].push_back(order[i]);
        }
    }
    // Ascending, so the border checks run in instance order as the full scan did.
    for (std::vector<int>& t : touching_) std::sort(t.begin(), t.end());
}

bool SeedMapMethod::Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                              double tMax, NurbsHit* hit, MethodCounters& counters) const {
    return clip_.Intersect(instance, ray, tMin, tMax, hit, counters);
}

bool SeedMapMethod::IntersectSecondary(const NurbsInstance& instance, const WorldRay& ray,
                                       double tMin, double tMax, const glm::dvec2* startUv,
                                       bool anyHit, NurbsHit* hit, MethodCounters& counters) const {
    return clip_.IntersectSecondary(instance, ray, tMin, tMax, startUv, anyHit, hit, counters);
}

int SeedMapMethod::ReportIndex(int k) const {
    return instances_[k].instance.instanceIndex >= 0 ? instances_[k].instance.instanceIndex : k;
}

void SeedMapMethod::Record(const Counts& c, MethodCounters& counters) const {
    // Fixed integer fields per ray; the map is touched once per ray, or once per tile when
    // batching (FlushCounters).
    Tally<kCountN> t;
    t.v[kSeeds] = c.seeds, t.v[kIterations] = c.iterations, t.v[kHandovers] = c.handovers;
    t.v[kClamps] = c.clamps, t.v[kPerturbations] = c.perturbations, t.v[kFailures] = c.failures;
    t.v[kNeighbourSeeds] = c.neighbourSeeds, t.v[kSilhouetteMisses] = c.silhouetteMisses;
    t.v[kVerifications] = c.verifications, t.v[kChecks] = c.checks,
    t.v[kBorderChecks] = c.borderChecks;
    t.v[kFallbacks] = c.fallbacks, t.v[kFallbackHits] = c.fallbackHits;
    TallyBatch<kCountN>::Record(CounterKey(), options_.batchCounters, t, kCountNames, counters);
}

void SeedMapMethod::FlushCounters(MethodCounters& counters) const {
    TallyBatch<kCountN>::Flush(CounterKey(), counters);
    clip_.FlushCounters(counters);
}

double SeedMapMethod::Tolerance(double depth) const {
    const double footprint =
        projection_.Orthographic() ? pixelAngle_ : pixelAngle_ * std::max(depth, 0.0);
    double tol = options_.relativeTolerance * sceneDiagonal_;
    if (footprint > 0) tol = std::min(tol, options_.footprintFraction * footprint);
    return std::max(tol, 1e-14 * sceneDiagonal_);
}

std::vector<SeedMapMethod::Visible> SeedMapMethod::FindVisible(int width, int height) const {
    const bool ortho = projection_.Orthographic();
    std::vector<Visible> visible;
    const double margin = 4.0 / std::min(width, height);
    for (int k = 0; k < int(instances_.size()); ++k) {
        const InstanceData& d = instances_[k];
        if (!d.pieces || d.pieces->PieceCount() == 0 || d.worldBounds.Empty()) continue;
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        bool allFront = true;
        double aMin = HUGE_VAL, aMax = -HUGE_VAL, bMin = HUGE_VAL, bMax = -HUGE_VAL;
        for (int c = 0; c < 8; ++c) {
            const nurbs::Bounds3& b = d.worldBounds;
            glm::dvec3 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y,
                         (c & 4) ? b.hi.z : b.lo.z);
            const glm::dvec3 q = projection_.ToCamera(p);
            lo = std::min(lo, q.z), hi = std::max(hi, q.z);
            if (!ortho && q.z <= 0) {
                allFront = false;
                continue;
            }
            const double a = ortho ? q.x : q.x / q.z, bb = ortho ? q.y : q.y / q.z;
            aMin = std::min(aMin, a), aMax = std::max(aMax, a);
            bMin = std::min(bMin, bb), bMax = std::max(bMax, bb);
        }
        if (hi <= 0) continue;  // behind the camera
        if (allFront && (aMin > 0.5 + margin || aMax < -0.5 - margin || bMin > 0.5 + margin ||
                         bMax < -0.5 - margin))
            continue;
        // The screen box in pixels (only when the whole box is in front of the camera).
        visible.push_back({k, lo, hi, allFront, (aMin + 0.5) * width, (0.5 - bMax) * height,
                           (aMax + 0.5) * width, (0.5 - bMin) * height});
    }
    return visible;
}

void SeedMapMethod::DepthRange(const std::vector<Visible>& visible, double* zNear,
                               double* zFar) const {
    double zMin = HUGE_VAL, zMax = -HUGE_VAL;
    for (const Visible& v : visible) zMin = std::min(zMin, v.zMin), zMax = std::max(zMax, v.zMax);
    if (projection_.Orthographic()) {
        *zNear = std::max(zMin, 0.0) - 1e-3 * (zMax - zMin) - 1e-12;
        *zFar = zMax + 1e-2 * (zMax - zMin) + 1e-12;
    } else {
        *zNear = std::max(zMin * 0.99, zMax * 1e-5);
        *zFar = zMax * 1.01;
    }
}

namespace {

// A pixel coordinate clamped in double first: a box just in front of the camera plane projects
// to coordinates beyond int's range.
int ClampedPixel(double v, int size) {
    return int(std::floor(std::clamp(v, -2.0, size + 1.0)));
}

}  // namespace

bool SeedMapMethod::SpanInView(int k, int iu, int iv, int width, int height) const {
    const PieceSet& set = *instances_[k].pieces;
    if (iu >= set.PiecesU() || iv >= set.PiecesV()) return true;
    const nurbs::BezierPatch& piece = set.Piece(iu + iv * set.PiecesU());
    nurbs::Bounds3 box;
    for (const glm::dvec4& c : piece.points) box.Extend(glm::dvec3(c) / c.w);
    // The tests are linear in camera coordinates, so a box whose corners all pass one holds
    // only points that pass it: the piece's surface and its triangles (inside its control hull)
    // project wholly off the image, or lie behind the camera.
    const bool ortho = projection_.Orthographic();
    const double s = 0.5 + 4.0 / std::min(width, height);  // FindVisible's margin
    bool behind = !ortho, right = true, left = true, below = true, above = true;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                           (c & 4) ? box.hi.z : box.lo.z);
        const glm::dvec3 q = projection_.ToCamera(
            glm::dvec3(instances_[k].instance.worldFromObject * glm::dvec4(p, 1.0)));
        const double z = ortho ? 1.0 : q.z;
        behind = behind && q.z <= 0;
        right = right && q.x > s * z, left = left && q.x < -s * z;
        above = above && q.y > s * z, below = below && q.y < -s * z;
    }
    return !(behind || right || left || above || below);
}

void SeedMapMethod::AddToSeedMesh(const Visible& vis, double zNear, double zFar, int width,
                                  int height, SeedMesh& mesh, std::vector<CheckedBox>& checked,
                                  nurbs::Tessellation& tess, std::vector<std::uint32_t>& remap) {
    const bool ortho = projection_.Orthographic();
    const InstanceData& d = instances_[vis.k];
    const nurbs::Surface& surface = d.pieces->Surface();
    const double depth = ortho ? 1.0 : std::max(vis.zMin, zNear);
    const double pixWorld = ortho ? pixelAngle_ : pixelAngle_ * depth;
    const double scale = std::max(MaxScale(d.instance.worldFromObject), 1e-300);
    const double tolObject = options_.seedTolerancePixels * pixWorld / scale;
    // A box under coarsePixels both ways is one clip answers for in every pixel (below): one
    // cell per span, and no need to measure the surface for a finer grid. Not for trimmed
    // patches, whose grid must follow their loops.
    const bool coarse = vis.boxed && !d.instance.surface->TrimRegion() &&
                        vis.x1 - vis.x0 < std::min(options_.coarsePixels, options_.tinyPixels) &&
                        vis.y1 - vis.y0 < std::min(options_.coarsePixels, options_.tinyPixels);
    nurbs::Resolution res = coarse
                                ? nurbs::Resolution{1, 1}
                                : nurbs::ChooseResolution(surface, tolObject, options_.maxPerSpan);
    if (coarse) ++buildStats_.coarseInstances;
    if (d.instance.surface->TrimRegion()) {
        // Triangles wholly in a hole are left out of the map (below): a flat patch's two
        // triangles would leave none, so a trimmed patch gets a grid fine enough to follow
        // its loops.
        res.perSpanU = std::max(res.perSpanU, std::min(kTrimmedPerSpan, options_.maxPerSpan));
        res.perSpanV = std::max(res.perSpanV, std::min(kTrimmedPerSpan, options_.maxPerSpan));
    }
    const bool capped = res.perSpanU >= options_.maxPerSpan || res.perSpanV >= options_.maxPerSpan;
    nurbs::TessellateOptions topt;
    topt.normals = false;  // the map draws positions
    // An instance reaching off the image or behind the camera: its spans that cannot reach the
    // image are neither evaluated nor drawn. Not when the checks below (boxed instances only)
    // measure the whole grid: a closed surface's loops, a capped grid's deviation.
    const bool partial =
        !vis.boxed || vis.x0 < 0 || vis.y0 < 0 || vis.x1 > width || vis.y1 > height;
    const bool measured = vis.boxed && (capped || d.pieces->ClosedU() || d.pieces->ClosedV());
    std::size_t culled = 0;
    std::vector<std::int8_t> spanIn;  // per span: -1 not asked yet, else SpanInView's answer
    if (options_.cullSpans && partial && !measured) {
        const int nu = d.pieces->PiecesU();
        spanIn.assign(std::size_t(nu) * d.pieces->PiecesV(), -1);
        // nu by value: the lambda runs in Tessellate, after this block has ended.
        topt.keepSpan = [&, nu](int iu, int iv) {  // asked once per grid cell
            if (iu >= nu || std::size_t(iu + iv * nu) >= spanIn.size()) return true;
            std::int8_t& in = spanIn[std::size_t(iu + iv * nu)];
            if (in < 0) {
                in = SpanInView(vis.k, iu, iv, width, height) ? 1 : 0;
                culled += in ? 0 : 1;
            }
            return in != 0;
        };
    }
    nurbs::Tessellate(surface, res, topt, &tess, std::size_t(1) << 20);
    bool perTriangle = false;  // thin tube: its clip checks go where its triangles are
    if (vis.boxed) {
        // Tiny on screen, or tessellated too coarsely to be trusted (ChooseResolution meets
        // its tolerance unless a direction hit the cap; only then is the grid measured).
        const double wPx = vis.x1 - vis.x0, hPx = vis.y1 - vis.y0;
        bool check = wPx < options_.tinyPixels && hPx < options_.tinyPixels;
        bool thin = false;
        if (!check && (d.pieces->ClosedU() || d.pieces->ClosedV())) {
            // A tube thinner than a few pixels (at its far end): its near and far sides lie
            // within the seeds' error, so a seed cannot tell Newton which side is in front.
            const double farWorld = ortho ? pixelAngle_ : pixelAngle_ * std::max(vis.zMax, zNear);
            thin = check = LoopThickness(tess, d.pieces->ClosedU(), d.pieces->ClosedV()) * scale <
                           options_.tinyPixels * farWorld;
        }
        if (!check && capped)
            check = SeedGridDeviation(surface, tess) * scale > options_.untrustedPixels * pixWorld;
        // A thin tube's whole screen box would make every pixel of a thin ring's disc ask clip
        // (24 thin tori: 15 clip calls per camera ray, slower than clip alone); uncapped, its
        // grid is within seedTolerancePixels of the surface, so its triangles say where it is.
        perTriangle = thin && !capped;
        if (check && !perTriangle)
            checked.push_back(
                {vis.k,
                 {ClampedPixel(vis.x0, width) - 1, ClampedPixel(vis.y0, height) - 1,
                  ClampedPixel(vis.x1, width) + 1, ClampedPixel(vis.y1, height) + 1}});
    }
    if (perTriangle) {
        // Each triangle's pixel box (those in holes too), widened by the seeds' error. A closed
        // surface's spans are never left out, so every vertex has its point.
        std::vector<glm::dvec2> image(tess.points.size());
        for (std::size_t i = 0; i < tess.points.size(); ++i)
            image[i] = projection_.ImageOf(
                projection_.ToCamera(
                    glm::dvec3(d.instance.worldFromObject * glm::dvec4(tess.points[i], 1.0))),
                width, height);
        const double grow = options_.seedTolerancePixels + 1.0;
        for (std::size_t t = 0; t + 2 < tess.indices.size(); t += 3) {
            const glm::dvec2 a = image[tess.indices[t]], b = image[tess.indices[t + 1]],
                             c = image[tess.indices[t + 2]];
            const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
            checked.push_back(
                {vis.k,
                 {ClampedPixel(lo.x - grow, width), ClampedPixel(lo.y - grow, height),
                  ClampedPixel(hi.x + grow, width), ClampedPixel(hi.y + grow, height)}});
        }
    }
    // The vertices the triangles use, numbered in grid order (all of them unless spans were
    // left out or, below, a trimmed patch's triangles in holes).
    const nurbs::Trim* trim = d.instance.surface->TrimRegion();
    const std::uint32_t kUnused = ~std::uint32_t(0);
    remap.assign(tess.points.size(), kUnused);
    std::size_t kept = 0;  // index values kept in tess.indices, front to back
    for (std::size_t t = 0; t + 2 < tess.indices.size(); t += 3) {
        if (trim) {
            // A triangle wholly in a hole is not drawn: the pixels there get the seeds of what
            // lies behind. Its (u, v) box is widened by its own size, so a triangle next to a
            // trim edge (where a seed's (u, v) may lie across it) is kept.
            const glm::dvec2 a = tess.uv[tess.indices[t]], b = tess.uv[tess.indices[t + 1]],
                             c = tess.uv[tess.indices[t + 2]];
            const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
            if (trim->BoxOutside(lo - (hi - lo), hi + (hi - lo))) continue;
        }
        for (int j = 0; j < 3; ++j) {
            remap[tess.indices[t + j]] = 0;
            tess.indices[kept++] = tess.indices[t + j];
        }
    }
    tess.indices.resize(kept);
    buildStats_.culledSpans += culled;
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    std::uint32_t next = base;
    for (std::size_t i = 0; i < tess.points.size(); ++i) {
        if (remap[i] == kUnused) continue;
        const glm::dvec3 w =
            glm::dvec3(d.instance.worldFromObject * glm::dvec4(tess.points[i], 1.0));
        const glm::dvec3 q = projection_.ToCamera(w);
        const glm::dvec4 c = projection_.ClipOf(q, zNear, zFar);
        SeedVertex v;
        v.clip[0] = float(c.x), v.clip[1] = float(c.y), v.clip[2] = float(c.z),
        v.clip[3] = float(c.w);
        v.params[0] = float(tess.uv[i].x), v.params[1] = float(tess.uv[i].y);
        v.params[2] = float(q.z), v.params[3] = 1.0f;
        v.id = std::uint32_t(vis.k) + 1;
        remap[i] = next++;
        mesh.vertices.push_back(v);
    }
    for (const std::uint32_t i : tess.indices) mesh.indices.push_back(remap[i]);
}

bool SeedMapMethod::EnsureRasterizer(std::string* error) {
    if (!rasterizer_ && !rasterizerFailed_) {
        rasterizer_ = SeedRasterizer::Create(error);
        buildStats_.loadSeconds = gl::LoadSeconds();
        if (rasterizer_) buildStats_.contextSeconds = rasterizer_->CreateSeconds();
        rasterizerFailed_ = !rasterizer_;
    }
    return rasterizer_ != nullptr;
}

// The map holds only the pixels the visible boxes project to, with the 3x3 neighbourhood's
// margin and some for float rounding: outside them no triangle can land, so every pixel there
// shows no surface and is uniform, as a whole-image map would have it. The teapot at 512x512
// covers about a third of the image: the framebuffer, its clear, the read-back and
// ClassifyPixels shrink with it. A box reaching behind the camera has no screen box.
PixelRect SeedMapMethod::MapRect(const std::vector<Visible>& visible, int width, int height) {
    PixelRect rect{0, 0, width, height};
    if (!std::all_of(visible.begin(), visible.end(), [](const Visible& v) { return v.boxed; }))
        return rect;
    constexpr int kMargin = 3;
    auto lo = [](double v, int size) {
        return int(std::floor(std::clamp(v, -8.0, size + 8.0))) - kMargin;
    };
    auto hi = [](double v, int size) {
        return int(std::floor(std::clamp(v, -8.0, size + 8.0))) + 1 + kMargin;
    };
    rect = {width, height, 0, 0};
    for (const Visible& v : visible) {
        rect.x0 = std::min(rect.x0, lo(v.x0, width)), rect.x1 = std::max(rect.x1, hi(v.x1, width));
        rect.y0 = std::min(rect.y0, lo(v.y0, height)),
        rect.y1 = std::max(rect.y1, hi(v.y1, height));
    }
    return rect;
}

void SeedMapMethod::FinishMap(const std::vector<CheckedBox>& checked, int width, int height) {
    ClassifyPixels();
    checks_.Build(checked, width, height);
    buildStats_.checkedInstances = checked.size();
    buildStats_.haveMap = true;
}

void SeedMapMethod::BuildForCamera(const scene::Camera& camera, int width, int height) {
    const auto t0 = std::chrono::steady_clock::now();
    projection_ = CameraProjection(camera);
    width_ = width, height_ = height;
    map_ = SeedMap{};
    buildStats_ = SeedMapBuildStats{};
    if (!projection_.Valid() || width <= 0 || height <= 0) {
        warning_ = "seedmap: the camera cannot form an image; camera rays use clip";
        return;
    }
    const double rightLen = glm::length(camera.right), upLen = glm::length(camera.up);
    pixelAngle_ = std::min(rightLen / width, upLen / height);
    depthUnit_ = std::max(glm::length(camera.direction), 1e-300);

    const std::vector<Visible> visible = FindVisible(width, height);
    buildStats_.instancesInView = visible.size();
    if (visible.empty()) {
        // Nothing to rasterise: an empty map answers every camera ray without loading OpenGL.
        map_.width = width, map_.height = height;  // holds no pixel: none shows a surface
        FinishMap({}, width, height);
        buildStats_.totalSeconds = Since(t0);
        return;
    }
    double zNear, zFar;
    DepthRange(visible, &zNear, &zFar);

    // Each visible instance tessellated as densely as its nearest depth needs.
    const auto tTess = std::chrono::steady_clock::now();
    SeedMesh mesh;
    std::vector<CheckedBox> checked;
    nurbs::Tessellation tess;
    std::vector<std::uint32_t> remap;
    for (const Visible& vis : visible)
        AddToSeedMesh(vis, zNear, zFar, width, height, mesh, checked, tess, remap);
    buildStats_.tessellateSeconds = Since(tTess);
    buildStats_.vertices = mesh.vertices.size();
    buildStats_.triangles = mesh.indices.size() / 3;

    std::string error;
    if (!EnsureRasterizer(&error)) {
        warning_ = "seedmap: no OpenGL seed map (" +
                   (error.empty() ? std::string("unavailable") : error) + "); camera rays use clip";
        buildStats_.totalSeconds = Since(t0);
        return;
    }
    if (!rasterizer_->Render(mesh, width, height, MapRect(visible, width, height), &map_, &error)) {
        warning_ = "seedmap: " + error + "; camera rays use clip";
        map_ = SeedMap{};
        buildStats_.totalSeconds = Since(t0);
        return;
    }
    buildStats_.rasterSeconds = rasterizer_->RenderSeconds();
    FinishMap(checked, width, height);
    buildStats_.heldPixels = std::size_t(map_.rect.Width()) * std::size_t(map_.rect.Height());
    buildStats_.totalSeconds = Since(t0);
}

void SeedMapMethod::ClassifyPixels() {
    // A pixel is uniform when its 3x3 neighbourhood shows the same id at about the same depth;
    // otherwise it lies at a silhouette, a border between surfaces, or a fold (a part of a
    // surface occluding another part of itself), and gets the careful path.
    // Separably, because it is on the seed map's serial path: per pixel first whether its row
    // neighbours share its id and their depth range, then the same over the rows above and
    // below. "Same depth" is |d - d0| <= 0.02 d0 for every neighbour d, that is for the
    // neighbourhood's least and greatest depth (float rounding is monotone, so this is the
    // per-neighbour test exactly). A NaN depth fails no comparison, as in the per-neighbour
    // test: the ranges skip it (they start empty and take a depth only by comparison).
    // Over the held rectangle only: outside it no pixel shows a surface, so its border pixels'
    // neighbours outside are background as theirs inside are (the rectangle has a margin).
    const PixelRect& r = map_.rect;
    const int W = r.Width(), H = r.Height();
    const std::size_t n = std::size_t(W) * H;
    uniform_.assign(n, 0);
    if (n == 0) return;
    // The row pass's results for the three rows a pixel looks at, in a ring of three row
    // buffers (a whole-map copy would cost 9 bytes per pixel at the seed map's peak).
    std::vector<std::uint8_t> rowSame(std::size_t(W) * 3);
    std::vector<float> rowLo(std::size_t(W) * 3), rowHi(std::size_t(W) * 3);
    const std::uint32_t* ids = map_.ids.data();
    const float* params = map_.params.data();
    auto rowPass = [&](int y) {
        const std::size_t slot = std::size_t(y % 3) * W;
        for (int x = 0; x < W; ++x) {
            const std::uint32_t id0 = ids[std::size_t(y) * W + x];
            float lo = HUGE_VALF, hi = -HUGE_VALF;
            bool same = true;
            for (int qx = std::max(x - 1, 0); qx <= std::min(x + 1, W - 1); ++qx) {
                const std::size_t q = std::size_t(y) * W + qx;
                same = same && ids[q] == id0;
                const float d = params[q * 4 + 2];
                if (d < lo) lo = d;
                if (d > hi) hi = d;
            }
            rowSame[slot + x] = same ? 1 : 0, rowLo[slot + x] = lo, rowHi[slot + x] = hi;
        }
    };
    rowPass(0);
    for (int y = 0; y < H; ++y) {
        if (y + 1 < H) rowPass(y + 1);
        const std::size_t own = std::size_t(y % 3) * W;
        for (int x = 0; x < W; ++x) {
            const std::size_t i = std::size_t(y) * W + x;
            const std::uint32_t id0 = ids[i];
            bool same = rowSame[own + x] != 0;
            float lo = rowLo[own + x], hi = rowHi[own + x];
            for (int qy : {y - 1, y + 1}) {
                if (!same) break;
                if (qy < 0 || qy >= H) continue;
                const std::size_t j = std::size_t(qy % 3) * W + x;
                same = rowSame[j] != 0 && ids[std::size_t(qy) * W + x] == id0;
                if (rowLo[j] < lo) lo = rowLo[j];
                if (rowHi[j] > hi) hi = rowHi[j];
            }
            if (same && id0 != 0) {
                const float depth0 = params[i * 4 + 2];
                same = !(hi - depth0 > 0.02f * depth0) && !(depth0 - lo > 0.02f * depth0);
            }
            uniform_[i] = same ? 1 : 0;
        }
    }
}

void SeedMapMethod::ReportTimings(std::map<std::string, double>& timings) const {
    timings["seedmap.build"] += buildStats_.totalSeconds;
    timings["seedmap.gl_load"] += buildStats_.loadSeconds;
    timings["seedmap.gl_context"] += buildStats_.contextSeconds;
    timings["seedmap.tessellate"] += buildStats_.tessellateSeconds;
    timings["seedmap.raster"] += buildStats_.rasterSeconds;
}

// The paper's Newton iteration with Cramer's rule, a documented hot kernel kept whole (about
// 150 lines): each iteration's evaluation, step, clamp and convergence test share the same
// local state, and the method's profile and failure modes (docs/method.md) are read against
// this one function.
bool SeedMapMethod::NewtonFromSeed(int k, const WorldRay& ray, double u0, double v0,
                                   double seedDepth, double tMin, double tMax, NurbsHit* hit,
                                   Counts* counts, std::vector<glm::dvec3>* trace,
                                   NewtonDetail* detail) const {
    if (detail) *detail = NewtonDetail{detail->wantCosine};
    if (k < 0 || k >= int(instances_.size())) return false;
    const InstanceData& d = instances_[k];
    const PieceSet* set = d.pieces;
    if (!set || set->PieceCount() == 0) return false;
    NewtonTrace* const tr = ActiveTrace();  // null unless probing
    ++counts->seeds;
    glm::dvec3 o, dir;
    ToObjectSpace(d.instance, ray, &o, &dir);
    const double dirLen2 = glm::dot(dir, dir), worldLen = glm::length(ray.direction);
    if (!(dirLen2 > 0) || !(worldLen > 0) || !std::isfinite(u0) || !std::isfinite(v0)) {
        if (tr) tr->Add(TraceKind::End).end = TraceEnd::BadStart;
        ++counts->failures;
        return false;
    }
    const RayPlanes planes(o, dir);
    const double tolObject = Tolerance(seedDepth) * std::sqrt(dirLen2) / worldLen;
    const nurbs::Surface& surface = set->Surface();
    const glm::dvec2 ur = surface.URange(), vr = surface.VRange();
    double u = std::clamp(u0, ur.x, ur.y), v = std::clamp(v0, vr.x, vr.y);
    int pk = set->FindPiece(u, v);
    if (pk < 0) {
        if (tr) tr->Add(TraceKind::End).end = TraceEnd::BadStart;
        ++counts->failures;
        return false;
    }
    const nurbs::BezierPatch* piece = &set->Piece(pk);
    glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
    ProjectNet(planes, piece->points.data(), int(piece->points.size()), net);
    double wMin = set->MinWeight(pk);
    double prev = HUGE_VAL;
    int grows = 0, perturbs = 0, clamps = 0, iterations = 0;
    // Sign of det J at the seed: the side of the surface the map drew there. The sign of det in
    // piece-local parameters is that of (S_u x S_v)·d, the same on every piece.
    double seedDet = 0;
    if (tr) {
        TraceEvent& ev = tr->Add(TraceKind::Start);
        ev.object = d.instance.objectIndex, ev.piece = pk, ev.u = u, ev.v = v,
        ev.tolerance = tolObject;
    }
    for (int it = 0;; ++it) {
        const double du = piece->u1 - piece->u0, dv = piece->v1 - piece->v0;
        const double s = (u - piece->u0) / du, r = (v - piece->v0) / dv;
        const ProjectedEval e = EvaluateNetAny(net, piece->degreeU, piece->degreeV, s, r);
        const double g = glm::length(e.g);
        if (trace) trace->push_back({u, v, g / wMin});
        const double det = e.gs.x * e.gr.y - e.gr.x * e.gs.y;
        if (it == 0) seedDet = det;
        if (g <= tolObject * wMin) {
            // A root facing the other way than the seed lies behind a fold or on the far side
            // of a thin object (Newton crossed over): the caller has clip look for a nearer one.
            if (detail) {
                detail->flipped = !(seedDet * det > 0);
                if (detail->wantCosine) detail->cosine = RootCosine(planes, *piece, s, r, e);
            }
            const glm::dvec4 h = EvaluatePieceHomogeneous(*piece, u, v);  // fixed-degree path
            const double t = h.w > 0 ? planes.ParameterOf(glm::dvec3(h) / h.w) : -HUGE_VAL;
            counts->iterations += std::uint64_t(iterations);
            if (tr) {
                TraceEvent& ev = tr->Add(TraceKind::End);
                ev.end = t > tMin && t < tMax ? TraceEnd::Converged : TraceEnd::OutOfRange;
                ev.u = u, ev.v = v, ev.f = e.g / wMin, ev.residual = g / wMin, ev.t = t,
                ev.count = iterations;
            }
            if (!(t > tMin && t < tMax)) break;
            if (!d.instance.surface->InTrim(u, v)) {
                if (tr) {
                    TraceEvent& ev = tr->Add(TraceKind::Trimmed);
                    ev.u = u, ev.v = v, ev.t = t;
                }
                if (detail) detail->trimmed = true;
                break;
            }
            hit->t = t;
            hit->uv = {u, v};
            hit->iterations = iterations;
            hit->method = IdOf(scene::NurbsMethod::SeedMap);
            return true;
        }
        if (it >= options_.maxIterations) {
            if (tr) TraceStop(tr, TraceEnd::MaxIterations, u, v, e.g / wMin);
            break;
        }
        if (g >= prev && ++grows > 2) {
            if (tr) TraceStop(tr, TraceEnd::Diverging, u, v, e.g / wMin);
            break;
        }
        prev = g;
        const double jn = glm::length(e.gs) * glm::length(e.gr);
        double nu, nv;
        if (!(std::abs(det) > 1e-12 * jn) || !std::isfinite(det)) {
            // Singular Jacobian: step towards the piece centre and try again.
            if (++perturbs > 2) {
                if (tr) TraceStop(tr, TraceEnd::Singular, u, v, e.g / wMin);
                break;
            }
            ++counts->perturbations;
            nu = u + (0.1 + 0.05 * perturbs) * (0.5 * (piece->u0 + piece->u1) - u);
            nv = v + (0.1 + 0.05 * perturbs) * (0.5 * (piece->v0 + piece->v1) - v);
        } else {
            ++iterations;
            nu = u + du * (e.g.y * e.gr.x - e.g.x * e.gr.y) / det;
            nv = v + dv * (e.g.x * e.gs.y - e.g.y * e.gs.x) / det;
        }
        if (tr) {
            const bool newton = std::abs(det) > 1e-12 * jn && std::isfinite(det);
            TraceEvent& ev = tr->Add(newton ? TraceKind::Iteration : TraceKind::Perturbation);
            ev.u = u, ev.v = v, ev.f = e.g / wMin, ev.residual = g / wMin, ev.det = det;
            ev.step = {nu - u, nv - v};
            if (!std::isfinite(nu) || !std::isfinite(nv))
                TraceStop(tr, TraceEnd::Singular, u, v, e.g / wMin);
        }
        if (!std::isfinite(nu) || !std::isfinite(nv)) break;
        // Across the seam of a closed surface Newton continues on the other side.
        if (set->ClosedU() && (nu < ur.x || nu > ur.y)) {
            nu = ur.x + std::fmod(nu - ur.x, ur.y - ur.x);
            if (nu < ur.x) nu += ur.y - ur.x;
        }
        if (set->ClosedV() && (nv < vr.x || nv > vr.y)) {
            nv = vr.x + std::fmod(nv - vr.x, vr.y - vr.x);
            if (nv < vr.x) nv += vr.y - vr.x;
        }
        if (nu < ur.x || nu > ur.y || nv < vr.x || nv > vr.y) {
            // Leaving the surface: the root may be just inside its edge; clamp once.
            if (++clamps > 1) {
                if (tr) TraceStop(tr, TraceEnd::LeftDomain, nu, nv, e.g / wMin);
                if (detail) detail->leftDomain = true, detail->edgeUv = {u, v};
                break;
            }
            ++counts->clamps;
            nu = std::clamp(nu, ur.x, ur.y);
            nv = std::clamp(nv, vr.x, vr.y);
            if (tr) {
                TraceEvent& ev = tr->Add(TraceKind::Clamp);
                ev.u = nu, ev.v = nv;
            }
        }
        u = nu, v = nv;
        if (u < piece->u0 || u > piece->u1 || v < piece->v0 || v > piece->v1) {
            const int nk = set->FindPiece(u, v);
            if (nk < 0) {
                if (tr) TraceStop(tr, TraceEnd::LeftDomain, u, v, e.g / wMin);
                break;
            }
            if (nk != pk) {
                if (tr) {
                    TraceEvent& ev = tr->Add(TraceKind::Handover);
                    ev.piece = nk, ev.u = u, ev.v = v;
                }
                ++counts->handovers;
                pk = nk;
                piece = &set->Piece(pk);
                ProjectNet(planes, piece->points.data(), int(piece->points.size()), net);
                wMin = set->MinWeight(pk);
            }
        }
    }
    ++counts->failures;
    return false;
}

bool SeedMapMethod::ClipAll(const WorldRay& ray, double tMin, double tMax, int* instanceIndex,
                            NurbsHit* hit, MethodCounters& counters) const {
    bool found = false;
    double best = tMax;
    const glm::dvec3 invD(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
    for (int k = 0; k < int(instances_.size()); ++k) {
        const InstanceData& d = instances_[k];
        if (!d.pieces ||
            PieceSet::BoxEntry(d.worldBounds, ray.origin, invD, tMin, best) == HUGE_VAL)
            continue;
        NurbsHit h;
        if (clip_.Intersect(d.instance, ray, tMin, best, &h, counters)) {
            best = h.t;
            *hit = h;
            hit->method = kSeedMapFellBackToClip;
            *instanceIndex = ReportIndex(k);
            found = true;
        }
    }
    return found;
}

bool SeedMapMethod::DepthSuspect(const WorldRay& ray, const NurbsHit& hit, double seedDepth) const {
    // Newton may converge to another root of the same surface (a fold, the far side). The seed's
    // depth is the rasterised nearest surface, so a root much deeper than it is suspect: clip
    // then decides. Nearer roots are fine (the tessellation lies behind a convex surface).
    const double depth = projection_.ToCamera(ray.origin + hit.t * ray.direction).z;
    return depth > seedDepth * 1.02 + 1e-9 * sceneDiagonal_;
}

double SeedMapMethod::FootprintDepth(double depth) const {
    // A pixel's width in world units, expressed in camera depth units (|direction|).
    const double footprint =
        projection_.Orthographic() ? pixelAngle_ : pixelAngle_ * std::max(depth, 0.0);
    return footprint / depthUnit_;
}

bool SeedMapMethod::DeeperThanSeed(const WorldRay& ray, const NurbsHit& hit,
                                   double seedDepth) const {
    const double depth = projection_.ToCamera(ray.origin + hit.t * ray.direction).z;
    return depth > seedDepth + options_.verifyDepthPixels * FootprintDepth(seedDepth);
}

template <typename F>
void SeedMapMethod::ForEachBorderNeighbour(int k, glm::dvec2 uv, F&& f) const {
    // Newton left instance k across its edge at uv: the root may lie on the instance that
    // continues the surface there (the next patch of a multi-patch object), which the map
    // need not show in this pixel's neighbourhood when it is at a silhouette. The candidates
    // are the other instances whose box holds that edge point (with a margin of the tolerance).
    const InstanceData& d = instances_[k];
    const glm::dvec3 edge = glm::dvec3(d.instance.worldFromObject *
                                       glm::dvec4(d.pieces->Surface().Evaluate(uv.x, uv.y), 1.0));
    const double margin = 1e-6 * sceneDiagonal_;
    for (int j : touching_[std::size_t(k)]) {
        if (j == k || !instances_[j].pieces) continue;
        const nurbs::Bounds3& b = instances_[j].worldBounds;
        if (b.Empty() || edge.x < b.lo.x - margin || edge.y < b.lo.y - margin ||
            edge.z < b.lo.z - margin || edge.x > b.hi.x + margin || edge.y > b.hi.y + margin ||
            edge.z > b.hi.z + margin)
            continue;
        f(j);
    }
}

// One camera ray's search, in the phases IntersectCamera runs: the pixel's own seed when its
// neighbourhood is uniform, otherwise each distinct seed of the neighbourhood; clip for what
// Newton could not solve, for the instances across an edge Newton ran off, for the roots that
// need confirming, and for the instances the map marks for checking at this pixel.
struct SeedMapMethod::CameraRay {
    // A constructor, not aggregate initialisation, so that edges and cand stay uninitialised
    // until written (zeroing them would cost every ray half a kilobyte of stores).
    CameraRay(const SeedMapMethod& method, double x_, double y_, const WorldRay& ray_, double tMin_,
              double tMax_, MethodCounters& counters_, NewtonTrace* tr_)
        : m(method),
          x(x_),
          y(y_),
          ray(ray_),
          tMin(tMin_),
          tMax(tMax_),
          counters(counters_),
          tr(tr_) {}

    const SeedMapMethod& m;
    const double x, y;
    const WorldRay& ray;
    const double tMin, tMax;
    MethodCounters& counters;
    NewtonTrace* const tr;  // null unless probing
    int px = 0, py = 0;
    std::uint32_t id0 = 0;  // the instance the map shows at the pixel (0: none)
    bool uniform = true;    // the pixel's 3x3 neighbourhood shows one instance at one depth

    Counts c;
    bool found = false;  // the answer so far
    NurbsHit best;
    int bestK = -1;
    double bestDepth = HUGE_VAL;
    struct Edge {
        int k;
        glm::dvec2 uv;
        double seedDepth;
    };
    Edge edges[10];  // seeds whose Newton ran off their instance's edge, and where
    int nEdges = 0;

    // Each distinct id of the neighbourhood, seeded from its pixel nearest (x, y), plus the
    // seeds of same-id neighbours across a depth jump.
    struct Candidate {
        std::uint32_t id;
        int qx, qy;
        double dist;
    };
    Candidate cand[9];
    int nc = 0;
    bool failed[9] = {};
    bool verify[9] = {};   // converged, accepted, but clip must confirm there is no nearer root
    bool suspect[9] = {};  // Newton converged, but to a root DepthSuspect rejected
    bool trimmed = false;  // a seed's Newton converged into a hole of a trimmed surface
    glm::dvec3 invD{0};    // 1 / ray.direction, once a clip call needs it
    bool haveInvD = false;

    // Clip on instance k in front of `limit`: every answer that does not come from Newton.
    // A ray that misses the instance's world box (widened for rounding) in [tMin, limit] cannot
    // meet its surface: most checks of a tiny instance come from pixels of its box's margin.
    bool ClipNearer(int k, double limit) {
        if (!haveInvD) {
            invD = 1.0 / ray.direction;
            haveInvD = true;
        }
        if (PieceSet::BoxEntry(m.instances_[k].hitBounds, ray.origin, invD, tMin, limit) ==
            HUGE_VAL)
            return false;
        NurbsHit h;
        if (!m.clip_.Intersect(m.instances_[k].instance, ray, tMin, limit, &h, counters))
            return false;
        best = h;
        best.method = kSeedMapFellBackToClip;
        found = true;
        bestK = k;
        return true;
    }

    // The instances the map marks for checking here, then the answer.
    bool Finish(int* instanceIndex, NurbsHit* hit) {
        if (!m.checks_.Empty()) {
            const std::size_t p = std::size_t(py) * m.map_.width + px;
            for (const int* it = m.checks_.Begin(p); it != m.checks_.End(p); ++it) {
                const int k = *it;
                ++c.checks;
                if (tr) tr->Add(TraceKind::Fallback).object = m.instances_[k].instance.objectIndex;
                ClipNearer(k, found ? std::min(best.t, tMax) : tMax);
            }
        }
        m.Record(c, counters);
        // A root beyond tMax (Newton looks at any depth) answers the ray as a miss here.
        if (!found || !(best.t < tMax)) return false;
        *hit = best;
        *instanceIndex = m.ReportIndex(bestK);
        return true;
    }

    // A uniform neighbourhood: Newton from the pixel's own seed; true when it answered.
    bool TryOwnSeed() {
        const float* p = m.map_.Params(px, py);
        if (tr) TraceSeed(tr, px, py, false, m.instances_[int(id0) - 1].instance.objectIndex, p);
        // Newton looks for the root at any depth: one beyond tMax (the surface is behind
        // something the caller already hit) is an answer, not a failure for clip to redo.
        NurbsHit h;
        NewtonDetail nd;
        const bool ok = m.NewtonFromSeed(int(id0) - 1, ray, p[0], p[1], p[2], tMin, HUGE_VAL, &h,
                                         &c, nullptr, &nd);
        if (ok && !m.DepthSuspect(ray, h, p[2])) {
            found = true;
            best = h;
            bestK = int(id0) - 1;
            if (nd.flipped || m.DeeperThanSeed(ray, h, p[2])) {
                ++c.verifications;  // clip finds every root: one in front replaces this one
                ClipNearer(bestK, std::min(h.t, tMax));
            }
            return true;
        }
        if (tr && ok) tr->Add(TraceKind::Rejected).t = h.t;
        trimmed = trimmed || nd.trimmed;
        if (nd.leftDomain) edges[nEdges++] = {int(id0) - 1, nd.edgeUv, double(p[2])};
        return false;
    }

    void GatherCandidates() {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int qx = px + dx, qy = py + dy;
                if (!m.map_.Holds(qx, qy)) continue;  // no surface there (or off the image)
                const std::uint32_t id = m.map_.Id(qx, qy);
                if (id == 0) continue;
                const double ex = qx + 0.5 - x, ey = qy + 0.5 - y, dist = ex * ex + ey * ey;
                const float dq = m.map_.Params(qx, qy)[2];
                int j = 0;
                while (j < nc &&
                       !(cand[j].id == id &&
                         std::abs(m.map_.Params(cand[j].qx, cand[j].qy)[2] - dq) <= 0.02f * dq))
                    ++j;
                if (j == nc)
                    cand[nc++] = {id, qx, qy, dist};
                else if (dist < cand[j].dist)
                    cand[j] = {id, qx, qy, dist};
            }
    }

    // Newton from each candidate's seed; the nearest accepted root is the answer so far.
    void RunCandidates() {
        for (int j = 0; j < nc; ++j) {
            if (uniform) {  // the only candidate, the own seed, already failed
                failed[j] = true;
                continue;
            }
            const float* p = m.map_.Params(cand[j].qx, cand[j].qy);
            if (cand[j].qx != px || cand[j].qy != py) ++c.neighbourSeeds;
            if (tr)
                TraceSeed(tr, cand[j].qx, cand[j].qy, cand[j].qx != px || cand[j].qy != py,
                          m.instances_[int(cand[j].id) - 1].instance.objectIndex, p);
            NurbsHit h;
            NewtonDetail nd;
            nd.wantCosine = true;  // the grazing test below
            // A neighbour's seed on a sloped surface is nearer or farther than this pixel's hit
            // by nature; only a root deeper than both it and this pixel's own seed is suspect.
            const double refDepth = cand[j].id == id0
                                        ? std::max(double(p[2]), double(m.map_.Params(px, py)[2]))
                                        : double(p[2]);
            const bool converged = m.NewtonFromSeed(int(cand[j].id) - 1, ray, p[0], p[1], p[2],
                                                    tMin, HUGE_VAL, &h, &c, nullptr, &nd);
            if (converged && !m.DepthSuspect(ray, h, refDepth)) {
                // Here, at a silhouette, border or depth jump, a root met at a grazing angle may
                // have a second one just in front (a fold seen edge-on, the rim of a surface over
                // another). Checked once the nearest candidate is known (another seed may still
                // find a nearer root), also when this root is behind it: the surface may have
                // another root in front of that one.
                verify[j] = nd.flipped || nd.cosine < m.options_.grazingCos ||
                            m.DeeperThanSeed(ray, h, refDepth);
                if (!(h.t < (found ? best.t : tMax))) continue;  // behind a nearer hit
                best = h;
                found = true;
                bestK = int(cand[j].id) - 1;
                bestDepth = m.projection_.ToCamera(ray.origin + h.t * ray.direction).z;
            } else {
                if (tr && h.method == IdOf(scene::NurbsMethod::SeedMap))
                    tr->Add(TraceKind::Rejected).t = h.t;
                failed[j] = true;
                suspect[j] = converged;
                trimmed = trimmed || nd.trimmed;
                if (nd.leftDomain) edges[nEdges++] = {int(cand[j].id) - 1, nd.edgeUv, double(p[2])};
            }
        }
    }

    // Through a hole of a trimmed surface: clip on every instance the ray meets in front of the
    // answer so far (the farther root of the holed surface, the surfaces behind it).
    void ClipEverything() {
        const glm::dvec3 invD(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
        for (int k = 0; k < int(m.instances_.size()); ++k) {
            const InstanceData& d = m.instances_[k];
            const double limit = found ? std::min(best.t, tMax) : tMax;
            if (!d.pieces ||
                PieceSet::BoxEntry(d.worldBounds, ray.origin, invD, tMin, limit) == HUGE_VAL)
                continue;
            ++c.fallbacks;
            if (ClipNearer(k, limit)) ++c.fallbackHits;
        }
    }

    // What Newton could not solve goes to clip, unless a converged hit is clearly in front of it.
    void FallBack() {
        for (int j = 0; j < nc; ++j) {
            if (!failed[j]) continue;
            // A seed that converged to a rejected root proves the surface is under this pixel:
            // at a silhouette the true root lies deeper than the neighbour's seed by the
            // surface's steep slope there, so clip decides (stability suite, silhouette holes).
            if (id0 == 0 && !m.options_.fallbackWithoutOwnSeed && !suspect[j]) {
                // Outside the tessellated outline and no neighbour's seed converged: a miss at a
                // silhouette (clip here would cost more than all the Newton work of the image).
                ++c.silhouetteMisses;
                if (tr)
                    tr->Add(TraceKind::SilhouetteMiss).object =
                        m.instances_[int(cand[j].id) - 1].instance.objectIndex;
                continue;
            }
            const float* p = m.map_.Params(cand[j].qx, cand[j].qy);
            // A converged hit at about this seed's depth (a border shared with a neighbouring
            // surface) or nearer leaves nothing for clip to find in front of it - unless this is
            // the pixel's own seed, the surface the map drew nearest here, and the hit is on
            // another instance: the failed surface may be in front by less than the seeds'
            // error (duck, pixel 132,223: 0.7 %).
            const int k = int(cand[j].id) - 1;
            const bool own = cand[j].qx == px && cand[j].qy == py;
            if (found && double(p[2]) > bestDepth * (own && k != bestK ? 1.02 : 0.98)) continue;
            ++c.fallbacks;
            if (tr) tr->Add(TraceKind::Fallback).object = m.instances_[k].instance.objectIndex;
            if (ClipNearer(k, found ? best.t : tMax)) {
                ++c.fallbackHits;
                bestDepth = m.projection_.ToCamera(ray.origin + best.t * ray.direction).z;
            }
        }
    }

    // A seed that ran off its instance's edge points at the next instance: when nothing was
    // found, and when the seed lay in front of what was found by more than a pixel's footprint
    // (the continuing instance may pass in front of a farther surface at its silhouette:
    // teacup, pixel 330,318 at 512x512; or in front of its own instance's root where two
    // patches overlap: teapot, pixel 231,101 at 256x256, 0.45 % nearer).
    void CheckBorders() {
        for (int e = 0; e < nEdges; ++e)
            if (!found || edges[e].seedDepth < bestDepth - m.FootprintDepth(bestDepth))
                m.ForEachBorderNeighbour(edges[e].k, edges[e].uv, [&](int j) {
                    ++c.borderChecks;
                    ClipNearer(j, found ? best.t : tMax);
                });
    }

    // The accepted roots that need confirming, once per instance.
    void Verify() {
        for (int j = 0; j < nc; ++j) {
            if (!verify[j]) continue;
            bool done = false;
            for (int i = 0; i < j; ++i) done = done || (verify[i] && cand[i].id == cand[j].id);
            if (done) continue;
            ++c.verifications;
            ClipNearer(int(cand[j].id) - 1, found ? best.t : tMax);
        }
    }
};

bool SeedMapMethod::IntersectCamera(double x, double y, const WorldRay& ray, double tMin,
                                    double tMax, int* instanceIndex, NurbsHit* hit,
                                    MethodCounters& counters) const {
    NewtonTrace* const tr = ActiveTrace();  // null unless probing
    if (!buildStats_.haveMap) {
        if (tr) tr->Add(TraceKind::NoMap);
        ++counters["seedmap.nomap"];
        return ClipAll(ray, tMin, tMax, instanceIndex, hit, counters);
    }
    const int W = map_.width, H = map_.height;
    // Clamp in double first: a NaN or huge coordinate must not reach the int conversion. The
    // clamped value is >= 0, where truncation is floor (std::floor is a libm call per ray).
    const int px = int(std::clamp(std::isfinite(x) ? x : 0.0, 0.0, W - 1.0));
    const int py = int(std::clamp(std::isfinite(y) ? y : 0.0, 0.0, H - 1.0));
    // A pixel the map does not hold shows no surface, and neither do its neighbours.
    const bool held = map_.Holds(px, py);
    const std::uint32_t id0 = held ? map_.Id(px, py) : 0u;
    const bool uniform = !held || uniform_[map_.Index(px, py)] != 0;
    // Background with background all around and no instance to check here: a miss, counted as
    // nothing (most pixels of most images).
    if (uniform && id0 == 0 &&
        (checks_.Empty() ||
         checks_.Begin(std::size_t(py) * W + px) == checks_.End(std::size_t(py) * W + px)))
        return false;
    CameraRay q(*this, x, y, ray, tMin, tMax, counters, tr);
    q.px = px, q.py = py, q.id0 = id0, q.uniform = uniform;
    if (uniform) {
        if (id0 == 0 || q.TryOwnSeed()) return q.Finish(instanceIndex, hit);
    }
    q.GatherCandidates();
    q.RunCandidates();
    if (q.trimmed && options_.fallback) {
        q.ClipEverything();  // exact on every instance: nothing left to fall back or verify
        return q.Finish(instanceIndex, hit);
    }
    if (options_.fallback) q.FallBack();
    q.CheckBorders();
    q.Verify();
    return q.Finish(instanceIndex, hit);
}

}  // namespace nsc::render
