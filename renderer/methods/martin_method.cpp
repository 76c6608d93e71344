#include "renderer/methods/martin_method.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/counter_batch.h"
#include "renderer/methods/newton_trace.h"

namespace nsc::render {
namespace {

enum Count { kRays, kStarts, kIterations, kHits, kConverged, kGrew, kLeft, kMaxIter, kJitters, kN };
const std::string kNames[kN] = {"martin.rays",        "martin.starts",    "martin.iterations",
                                "martin.hits",        "martin.converged", "martin.grew",
                                "martin.left_domain", "martin.maxiter",   "martin.jitters"};

std::uint64_t Mix(std::uint64_t x) {  // splitmix64 finaliser
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

std::uint64_t Bits(double d) {
    std::uint64_t b;
    std::memcpy(&b, &d, sizeof b);
    return b;
}

// A deterministic per-ray random stream: the same ray and leaf give the same jitter on any thread.
struct RayRng {
    std::uint64_t state;
    RayRng(const WorldRay& ray, int leaf) {
        state = Mix(Bits(ray.origin.x) ^ Mix(Bits(ray.origin.y) ^ Mix(Bits(ray.origin.z))));
        state = Mix(state ^ Bits(ray.direction.x) ^
                    Mix(Bits(ray.direction.y) ^ Mix(Bits(ray.direction.z))));
        state = Mix(state ^ std::uint64_t(leaf));
    }
    double Next() {  // [0, 1)
        state = Mix(state);
        return double(state >> 11) * 0x1.0p-53;
    }
};

}  // namespace

MartinMethod::~MartinMethod() {
    TallyBatch<kN>::Discard(CounterKey());
}

std::vector<double> MartinRefinementKnots(const nurbs::Surface& s, bool alongU, double C,
                                          int maxPerSpan) {
    std::vector<double> out;
    if (!s.Valid() || !(C > 0)) return out;
    const int p = alongU ? s.DegreeU() : s.DegreeV();
    const int n = (alongU ? s.CountU() : s.CountV()) - 1;  // last control index along the curve
    const int rows = alongU ? s.CountV() : s.CountU();
    const std::vector<double>& U = alongU ? s.KnotsU() : s.KnotsV();
    if (p < 2) return out;  // straight in this direction: A = 0, nothing to insert
    auto P = [&](int k, int row) {
        return alongU ? s.ControlPoint(k, row) : s.ControlPoint(row, k);
    };
    for (int i = p; i <= n; ++i) {
        const double dt = U[i + 1] - U[i];
        if (!(dt > 0)) continue;
        int knots = 0;
        for (int row = 0; row < rows; ++row) {
            // V_k (k = i-p .. i-1) and A_k (k = i-p .. i-2): the derivative curves' control points
            // that act on span i (The NURBS Book Eq. 3.8 for curves).
            glm::dvec3 V[nurbs::kMaxOrder];
            int nv = 0;
            for (int k = i - p; k <= i - 1; ++k) {
                const double den = U[k + p + 1] - U[k + 1];
                V[nv++] = den > 0 ? double(p) * (P(k + 1, row) - P(k, row)) / den : glm::dvec3(0);
            }
            double maxA = 0, sumV = 0;
            for (int a = 0; a < nv; ++a) sumV += glm::length(V[a]);
            for (int a = 0; a + 1 < nv; ++a) {
                const int k = i - p + a;
                const double den = U[k + p + 1] - U[k + 2];
                if (den > 0)
                    maxA = std::max(maxA, double(p - 1) * glm::length(V[a + 1] - V[a]) / den);
            }
            const double meanV = sumV / std::max(nv, 1);
            if (!(meanV > 0) || !std::isfinite(maxA)) continue;
            const double count = C * maxA * std::pow(dt, 1.5) / std::sqrt(meanV);
            if (std::isfinite(count))
                knots = std::max(knots, int(std::min(std::ceil(count), double(maxPerSpan))));
        }
        for (int k = 1; k <= knots; ++k) out.push_back(U[i] + dt * double(k) / (knots + 1));
    }
    return out;
}

void MartinMethod::Build(std::span<const NurbsInstance> instances) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const NurbsInstance& inst : instances) {
        if (!inst.surface || !inst.surface->Valid() || sets_.count(inst.surface)) continue;
        const nurbs::Surface& s = *inst.surface;
        const std::vector<double> xu =
            MartinRefinementKnots(s, true, options_.flatness, options_.maxKnotsPerSpan);
        nurbs::Surface r = xu.empty() ? s : s.RefineKnotsU(xu);
        const std::vector<double> xv =
            MartinRefinementKnots(r, false, options_.flatness, options_.maxKnotsPerSpan);
        if (!xv.empty()) r = r.RefineKnotsV(xv);
        r.SetRange(s.URange(), s.VRange());
        Prepared p;
        p.refined = std::make_unique<nurbs::Surface>(std::move(r));
        p.pieces = std::make_unique<PieceSet>(*p.refined);
        sets_.emplace(inst.surface, std::move(p));
    }
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const PieceSet* MartinMethod::Pieces(const nurbs::Surface* surface) const {
    auto it = sets_.find(surface);
    return it == sets_.end() ? nullptr : it->second.pieces.get();
}

void MartinMethod::ReportTimings(std::map<std::string, double>& timings) const {
    timings["martin.build"] += buildSeconds_;
}

void MartinMethod::FlushCounters(MethodCounters& counters) const {
    TallyBatch<kN>::Flush(CounterKey(), counters);
}

bool MartinMethod::Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                             double tMax, NurbsHit* hit, MethodCounters& counters) const {
    Tally<kN> c;
    ++c.v[kRays];
    const PieceSet* set = Pieces(instance.surface);
    bool found = false;
    glm::dvec3 o, d;
    ToObjectSpace(instance, ray, &o, &d);
    if (set && set->PieceCount() > 0 && glm::dot(d, d) > 0 && std::isfinite(glm::dot(d, d))) {
        const RayPlanes planes(o, d);
        const double eps = options_.tolerance * set->Diagonal();
        const glm::dvec2 ur = set->Surface().URange(), vr = set->Surface().VRange();
        glm::dvec2 net[nurbs::kMaxOrder * nurbs::kMaxOrder];
        double best = tMax;
        NewtonTrace* const tr = ActiveTrace();  // null unless probing
        // (u, v), F, |F| at the end of a start, for the trace.
        auto stop = [&](TraceEnd why, double u, double v, glm::dvec2 f, double t) {
            TraceEvent& ev = tr->Add(TraceKind::End);
            ev.end = why, ev.u = u, ev.v = v, ev.f = f, ev.residual = glm::length(f), ev.t = t;
        };
        set->Traverse(o, d, tMin, &best, [&](int leaf) {
            ++c.v[kStarts];
            int pk = leaf;
            const nurbs::BezierPatch* piece = &set->Piece(pk);
            ProjectNet(planes, piece->points.data(), int(piece->points.size()), net);
            double wMin = set->MinWeight(pk);
            const double u0 = 0.5 * (piece->u0 + piece->u1), v0 = 0.5 * (piece->v0 + piece->v1);
            double u = u0, v = v0, prev = HUGE_VAL;
            RayRng rng(ray, leaf);
            if (tr) {
                TraceEvent& ev = tr->Add(TraceKind::Start);
                ev.object = instance.objectIndex, ev.piece = leaf, ev.u = u0, ev.v = v0;
                ev.tolerance = eps;
            }
            for (int it = 0;; ++it) {
                const double du = piece->u1 - piece->u0, dv = piece->v1 - piece->v0;
                const ProjectedEval e = EvaluateNetAny(net, piece->degreeU, piece->degreeV,
                                                       (u - piece->u0) / du, (v - piece->v0) / dv);
                const double g = glm::length(e.g);
                if (g < eps * wMin) {  // |F| = |G| / W < eps
                    const glm::dvec4 h = EvaluatePieceHomogeneous(*piece, u, v);
                    const double t = h.w > 0 ? planes.ParameterOf(glm::dvec3(h) / h.w) : -HUGE_VAL;
                    if (tr)
                        stop(t > tMin && t < best && instance.surface->InTrim(u, v)
                                 ? TraceEnd::Converged
                                 : TraceEnd::OutOfRange,
                             u, v, e.g / wMin, t);
                    // A root in a hole of a trimmed surface is none: the traversal goes on to
                    // the other leaves (farther roots of this surface).
                    if (t > tMin && t < best && instance.surface->InTrim(u, v)) {
                        ++c.v[kConverged];
                        best = t;
                        hit->t = t;
                        hit->uv = {u, v};
                        hit->iterations = it;
                        hit->method = IdOf(scene::NurbsMethod::Martin);
                        found = true;
                    }
                    break;
                }
                if (g > prev) {
                    if (tr) stop(TraceEnd::Diverging, u, v, e.g / wMin, 0);
                    ++c.v[kGrew];
                    break;
                }
                if (it >= options_.maxIterations) {
                    if (tr) stop(TraceEnd::MaxIterations, u, v, e.g / wMin, 0);
                    ++c.v[kMaxIter];
                    break;
                }
                prev = g;
                ++c.v[kIterations];
                const double det = e.gs.x * e.gr.y - e.gr.x * e.gs.y;
                const double jn = glm::length(e.gs) * glm::length(e.gr);
                double nu, nv;
                if (!(std::abs(det) > 1e-12 * jn) || !std::isfinite(det)) {
                    ++c.v[kJitters];
                    nu = u + 0.1 * rng.Next() * (u0 - u);
                    nv = v + 0.1 * rng.Next() * (v0 - v);
                } else {
                    nu = u + du * (e.g.y * e.gr.x - e.g.x * e.gr.y) / det;
                    nv = v + dv * (e.g.x * e.gs.y - e.g.y * e.gs.x) / det;
                }
                if (tr) {
                    const bool newton = std::abs(det) > 1e-12 * jn && std::isfinite(det);
                    TraceEvent& ev =
                        tr->Add(newton ? TraceKind::Iteration : TraceKind::Perturbation);
                    ev.u = u, ev.v = v, ev.f = e.g / wMin, ev.residual = g / wMin, ev.det = det;
                    ev.step = {nu - u, nv - v};
                }
                if (!(nu >= ur.x && nu <= ur.y && nv >= vr.x && nv <= vr.y)) {  // NaN too
                    if (tr) stop(TraceEnd::LeftDomain, nu, nv, e.g / wMin, 0);
                    ++c.v[kLeft];
                    break;
                }
                u = nu, v = nv;
                if (u < piece->u0 || u > piece->u1 || v < piece->v0 || v > piece->v1) {
                    const int nk = set->FindPiece(u, v);
                    if (nk < 0) {
                        if (tr) stop(TraceEnd::LeftDomain, u, v, e.g / wMin, 0);
                        ++c.v[kLeft];
                        break;
                    }
                    if (tr) {
                        TraceEvent& ev = tr->Add(TraceKind::Handover);
                        ev.piece = nk, ev.u = u, ev.v = v;
                    }
                    pk = nk;
                    piece = &set->Piece(pk);
                    ProjectNet(planes, piece->points.data(), int(piece->points.size()), net);
                    wMin = set->MinWeight(pk);
                }
            }
            return true;
        });
    }
    if (found) ++c.v[kHits];
    TallyBatch<kN>::Record(CounterKey(), options_.batchCounters, c, kNames, counters);
    return found;
}

}  // namespace nsc::render
