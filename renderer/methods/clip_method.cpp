#include "renderer/methods/clip_method.h"

#include <algorithm>

#include "renderer/methods/counter_batch.h"
#include "renderer/methods/newton_trace.h"
#include "renderer/methods/start_root.h"

namespace nsc::render {
namespace {

enum { kRays, kSteps, kHits, kExhausted, kUnprepared, kStartProved, kN };
const std::string kNames[kN] = {"clip.rays",      "clip.steps",      "clip.hits",
                                "clip.exhausted", "clip.unprepared", "clip.start_roots_proved"};

}  // namespace

ClipMethod::~ClipMethod() {
    TallyBatch<kN>::Discard(CounterKey());
}

void ClipMethod::Build(std::span<const NurbsInstance> instances) {
    std::size_t pieces = 0;
    for (const NurbsInstance& inst : instances) {
        if (!inst.surface || !inst.surface->Valid() || sets_.count(inst.surface)) continue;
        auto set = std::make_unique<PieceSet>(*inst.surface);
        pieces += std::size_t(set->PieceCount());
        sets_.emplace(inst.surface, std::move(set));
    }
    // The finest split the budget allows: a scene of many small patches gains little from
    // cutting them further and would pay for it in memory.
    split_ = 1;
    for (int s : {4, 3, 2})
        if (pieces * std::size_t(s * s) <= kSubPieceBudget) {
            split_ = s;
            break;
        }
    for (const auto& [surface, set] : sets_) {
        if (split_ == 1) {
            clipSets_[surface] = set.get();
            continue;
        }
        auto fine = std::make_unique<PieceSet>(*surface, split_);
        clipSets_[surface] = fine.get();
        splitSets_.emplace(surface, std::move(fine));
    }
    clipSetByIndex_.clear();
    for (const NurbsInstance& inst : instances) {
        // Dense indices only (the scene numbers its instances 0..n-1); others use the hash.
        if (inst.instanceIndex < 0 || std::size_t(inst.instanceIndex) >= 4 * instances.size() + 16)
            continue;
        auto it = clipSets_.find(inst.surface);
        if (it == clipSets_.end()) continue;
        if (clipSetByIndex_.size() <= std::size_t(inst.instanceIndex))
            clipSetByIndex_.resize(std::size_t(inst.instanceIndex) + 1, {nullptr, nullptr});
        clipSetByIndex_[std::size_t(inst.instanceIndex)] = {inst.surface, it->second};
    }
}

const PieceSet* ClipMethod::ClipSetOf(const NurbsInstance& instance) const {
    const std::size_t i = std::size_t(instance.instanceIndex);
    if (instance.instanceIndex >= 0 && i < clipSetByIndex_.size() &&
        clipSetByIndex_[i].first == instance.surface && instance.surface)
        return clipSetByIndex_[i].second;
    auto it = clipSets_.find(instance.surface);
    return it == clipSets_.end() ? nullptr : it->second;
}

const PieceSet* ClipMethod::Pieces(const nurbs::Surface* surface) const {
    auto it = sets_.find(surface);
    return it == sets_.end() ? nullptr : it->second.get();
}

template <typename F>
bool ClipMethod::Walk(const NurbsInstance& instance, const WorldRay& ray, double tMin, double* tMax,
                      const glm::dvec2* startUv, bool anyHit, ClipStats* stats, F&& onRoot) const {
    const PieceSet* set = ClipSetOf(instance);
    if (!set) return false;
    glm::dvec3 o, d;
    ToObjectSpace(instance, ray, &o, &d);
    if (!(glm::dot(d, d) > 0)) return false;
    const RayPlanes planes(o, d);
    const nurbs::Trim* const trim = instance.surface->TrimRegion();
    const int startPiece = startUv ? set->FindPiece(startUv->x, startUv->y) : -1;
    glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
    set->Traverse(o, d, tMin, tMax, [&](int k) {
        const nurbs::BezierPatch& piece = set->Piece(k);
        ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
        ClipQuery query;
        // A trimmed surface's first root may lie in a hole: any-hit needs them all then.
        query.stopAtFirst = anyHit && !trim;
        query.tMin = tMin, query.tMax = *tMax;
        if (k == startPiece &&
            ProveStartRoot(piece, net, planes, (startUv->x - piece.u0) / (piece.u1 - piece.u0),
                           (startUv->y - piece.v0) / (piece.v1 - piece.v0), tMin, &query))
            ++stats->startProved;
        if (query.exS0 <= 0 && query.exS1 >= 1 && query.exR0 <= 0 && query.exR1 >= 1)
            return true;  // the whole piece holds only the start root
        // Left uninitialised (ClipRoot's member initialisers: 1 kB of stores per piece visited;
        // the kernel writes the roots it reports).
        union Roots {
            Roots() {}
            ClipRoot r[32];
        } slots;
        ClipRoot* const roots = slots.r;
        const int n = ClipPieceRoots(piece, net, planes, options_, roots, 32, stats, &query);
        for (int i = 0; i < n; ++i) {
            if (trim && !trim->Inside(roots[i].u, roots[i].v)) continue;  // in a hole: no hit
            if (!onRoot(roots[i])) return false;
        }
        return true;
    });
    return true;
}

bool ClipMethod::Answer(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                        double tMax, const glm::dvec2* startUv, bool anyHit, NurbsHit* hit,
                        MethodCounters& counters) const {
    ClipStats stats;
    double best = tMax;
    ClipRoot bestRoot;
    bool found = false;
    NewtonTrace* const tr = ActiveTrace();  // null unless probing
    const bool built =
        Walk(instance, ray, tMin, &best, startUv, anyHit, &stats, [&](const ClipRoot& r) {
            if (tr) {
                TraceEvent& ev = tr->Add(TraceKind::ClipRoot);
                ev.object = instance.objectIndex, ev.u = r.u, ev.v = r.v, ev.t = r.t,
                ev.residual = r.distance;
            }
            if (r.t > tMin && r.t < best) {
                best = r.t;
                bestRoot = r;
                found = true;
                return !anyHit;
            }
            return true;
        });
    Tally<kN> c;
    if (!built) {
        c.v[kUnprepared] = 1;
        TallyBatch<kN>::Record(CounterKey(), batchCounters_, c, kNames, counters);
        return false;
    }
    if (tr) {
        TraceEvent& ev = tr->Add(TraceKind::ClipSummary);
        ev.object = instance.objectIndex, ev.count = stats.steps, ev.roots = stats.roots;
        ev.exhausted = stats.exhausted;
    }
    c.v[kRays] = 1, c.v[kSteps] = std::uint64_t(stats.steps), c.v[kExhausted] = stats.exhausted;
    c.v[kHits] = found, c.v[kStartProved] = std::uint64_t(stats.startProved);
    TallyBatch<kN>::Record(CounterKey(), batchCounters_, c, kNames, counters);
    if (!found) return false;
    hit->t = bestRoot.t;
    hit->uv = {bestRoot.u, bestRoot.v};
    hit->iterations = stats.steps;
    hit->method = IdOf(scene::NurbsMethod::Clip);
    return true;
}

bool ClipMethod::Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                           double tMax, NurbsHit* hit, MethodCounters& counters) const {
    return Answer(instance, ray, tMin, tMax, nullptr, false, hit, counters);
}

bool ClipMethod::IntersectSecondary(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                                    double tMax, const glm::dvec2* startUv, bool anyHit,
                                    NurbsHit* hit, MethodCounters& counters) const {
    return Answer(instance, ray, tMin, tMax, startUv, anyHit, hit, counters);
}

void ClipMethod::FlushCounters(MethodCounters& counters) const {
    TallyBatch<kN>::Flush(CounterKey(), counters);
}

std::vector<ClipRoot> ClipMethod::AllRoots(const NurbsInstance& instance, const WorldRay& ray,
                                           double tMin, double tMax) const {
    std::vector<ClipRoot> out;
    ClipStats stats;
    double limit = tMax;
    Walk(instance, ray, tMin, &limit, nullptr, false, &stats, [&](const ClipRoot& r) {
        if (r.t > tMin && r.t < tMax) out.push_back(r);
        return true;
    });
    std::sort(out.begin(), out.end(),
              [](const ClipRoot& a, const ClipRoot& b) { return a.t < b.t; });
    // Roots on a shared piece border are found from both pieces: merge equal points.
    std::vector<ClipRoot> merged;
    for (const ClipRoot& r : out)
        if (merged.empty() || std::abs(r.t - merged.back().t) > 1e-9 * (1 + std::abs(r.t)))
            merged.push_back(r);
    return merged;
}

}  // namespace nsc::render
