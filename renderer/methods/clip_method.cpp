#include "renderer/methods/clip_method.h"

#include <algorithm>

#include "renderer/methods/newton_trace.h"

namespace nsc::render {

void ClipMethod::Build(std::span<const NurbsInstance> instances) {
    for (const NurbsInstance& inst : instances) {
        if (!inst.surface || !inst.surface->Valid() || sets_.count(inst.surface)) continue;
        sets_.emplace(inst.surface, std::make_unique<PieceSet>(*inst.surface));
    }
}

const PieceSet* ClipMethod::Pieces(const nurbs::Surface* surface) const {
    auto it = sets_.find(surface);
    return it == sets_.end() ? nullptr : it->second.get();
}

template <typename F>
bool ClipMethod::Walk(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                      double* tMax, ClipStats* stats, F&& onRoot) const {
    const PieceSet* set = Pieces(instance.surface);
    if (!set) return false;
    glm::dvec3 o, d;
    ToObjectSpace(instance, ray, &o, &d);
    if (!(glm::dot(d, d) > 0)) return false;
    const RayPlanes planes(o, d);
    glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
    set->Traverse(o, d, tMin, tMax, [&](int k) {
        const nurbs::BezierPatch& piece = set->Piece(k);
        ProjectNet(planes, piece.points.data(), int(piece.points.size()), net);
        ClipPiece(piece, net, planes, options_, stats, [&](const ClipRoot& r) { onRoot(r); });
        return true;
    });
    return true;
}

bool ClipMethod::Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                           double tMax, NurbsHit* hit, MethodCounters& counters) const {
    ClipStats stats;
    double best = tMax;
    ClipRoot bestRoot;
    bool found = false;
    NewtonTrace* const tr = ActiveTrace();  // null unless probing
    const bool built = Walk(instance, ray, tMin, &best, &stats, [&](const ClipRoot& r) {
        if (tr) {
            TraceEvent& ev = tr->Add(TraceKind::ClipRoot);
            ev.object = instance.objectIndex, ev.u = r.u, ev.v = r.v, ev.t = r.t, ev.residual = r.distance;
        }
        if (r.t > tMin && r.t < best) {
            best = r.t;
            bestRoot = r;
            found = true;
        }
    });
    if (!built) {
        ++counters["clip.unprepared"];
        return false;
    }
    ++counters["clip.rays"];
    if (tr) {
        TraceEvent& ev = tr->Add(TraceKind::ClipSummary);
        ev.object = instance.objectIndex, ev.count = stats.steps, ev.roots = stats.roots;
        ev.exhausted = stats.exhausted;
    }
    counters["clip.steps"] += std::uint64_t(stats.steps);
    if (stats.exhausted) ++counters["clip.exhausted"];
    if (!found) return false;
    ++counters["clip.hits"];
    hit->t = bestRoot.t;
    hit->uv = {bestRoot.u, bestRoot.v};
    hit->iterations = stats.steps;
    hit->method = MethodId::Clip;
    return true;
}

std::vector<ClipRoot> ClipMethod::AllRoots(const NurbsInstance& instance, const WorldRay& ray,
                                           double tMin, double tMax) const {
    std::vector<ClipRoot> out;
    ClipStats stats;
    double limit = tMax;
    Walk(instance, ray, tMin, &limit, &stats, [&](const ClipRoot& r) {
        if (r.t > tMin && r.t < tMax) out.push_back(r);
    });
    std::sort(out.begin(), out.end(), [](const ClipRoot& a, const ClipRoot& b) { return a.t < b.t; });
    // Roots on a shared piece border are found from both pieces: merge equal points.
    std::vector<ClipRoot> merged;
    for (const ClipRoot& r : out)
        if (merged.empty() || std::abs(r.t - merged.back().t) > 1e-9 * (1 + std::abs(r.t)))
            merged.push_back(r);
    return merged;
}

}  // namespace nsc::render
