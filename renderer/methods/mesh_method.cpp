#include "renderer/methods/mesh_method.h"

#include <chrono>
#include <cmath>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/counter_batch.h"
#include "renderer/nurbs/surface.h"

namespace nsc::render {
namespace {

enum Count { kRays, kTests, kHits, kN };
const std::string kNames[kN] = {"mesh.rays", "mesh.triangle_tests", "mesh.hits"};

}  // namespace

MeshMethod::~MeshMethod() {
    TallyBatch<kN>::Discard(CounterKey());
}

void MeshMethod::Build(std::span<const NurbsInstance> instances) {
    const auto t0 = std::chrono::steady_clock::now();
    for (const NurbsInstance& inst : instances) {
        if (!inst.surface || !inst.surface->Valid() || meshes_.count(inst.surface)) continue;
        const nurbs::Surface& s = *inst.surface;
        nurbs::Resolution res;
        if (options_.chordalTolerance > 0) {
            const double diag = glm::length(s.HullBounds().Diagonal());
            res = nurbs::ChooseResolution(s, options_.chordalTolerance * (diag > 0 ? diag : 1.0),
                                          std::max(1, options_.maxSegmentsPerSpan));
        } else {
            res.perSpanU = res.perSpanV =
                std::clamp(options_.segmentsPerSpan, 1, std::max(1, options_.maxSegmentsPerSpan));
        }
        auto m = std::make_unique<Mesh>();
        m->tess = nurbs::Tessellate(s, res);
        const std::size_t nt = m->tess.indices.size() / 3;
        std::vector<math::Bounds3> boxes(nt);
        for (std::size_t k = 0; k < nt; ++k) {
            const glm::dvec3& a = m->tess.points[m->tess.indices[3 * k]];
            const glm::dvec3& b = m->tess.points[m->tess.indices[3 * k + 1]];
            const glm::dvec3& c = m->tess.points[m->tess.indices[3 * k + 2]];
            // Zero-area triangles (poles, collapsed edges) are never hit: leave them out.
            if (!(glm::length(glm::cross(b - a, c - a)) > 0)) continue;
            math::Bounds3 box(a, b);
            box.Extend(c);
            boxes[k] = box;
        }
        m->bvh.Build(boxes, 4);
        meshes_.emplace(inst.surface, std::move(m));
    }
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const MeshMethod::Mesh* MeshMethod::MeshOf(const nurbs::Surface* surface) const {
    auto it = meshes_.find(surface);
    return it == meshes_.end() ? nullptr : it->second.get();
}

std::size_t MeshMethod::TriangleCount() const {
    std::size_t n = 0;
    for (const auto& [s, m] : meshes_) n += m->tess.indices.size() / 3;
    return n;
}

void MeshMethod::ReportTimings(std::map<std::string, double>& timings) const {
    timings["mesh.build"] += buildSeconds_;
}

void MeshMethod::FlushCounters(MethodCounters& counters) const {
    TallyBatch<kN>::Flush(CounterKey(), counters);
}

bool MeshMethod::Intersect(const NurbsInstance& instance, const WorldRay& ray, double tMin,
                           double tMax, NurbsHit* hit, MethodCounters& counters) const {
    Tally<kN> c;
    ++c.v[kRays];
    const Mesh* m = MeshOf(instance.surface);
    bool found = false;
    glm::dvec3 o, d;
    ToObjectSpace(instance, ray, &o, &d);
    if (m && !m->bvh.Empty() && glm::dot(d, d) > 0) {
        const math::Ray r{o, d};
        double best = tMax;
        const auto& P = m->tess.points;
        const auto& I = m->tess.indices;
        m->bvh.Traverse(r, tMin, best, [&](std::uint32_t k, double& tFar) {
            ++c.v[kTests];
            // Möller–Trumbore in double precision.
            const glm::dvec3& a = P[I[3 * k]];
            const glm::dvec3 e1 = P[I[3 * k + 1]] - a, e2 = P[I[3 * k + 2]] - a;
            const glm::dvec3 pv = glm::cross(d, e2);
            const double det = glm::dot(e1, pv);
            if (det == 0 || !std::isfinite(det)) return false;
            const double inv = 1.0 / det;
            const glm::dvec3 tv = o - a;
            const double b1 = glm::dot(tv, pv) * inv;
            if (b1 < 0 || b1 > 1) return false;
            const glm::dvec3 qv = glm::cross(tv, e1);
            const double b2 = glm::dot(d, qv) * inv;
            if (b2 < 0 || b1 + b2 > 1) return false;
            const double t = glm::dot(e2, qv) * inv;
            if (!(t > tMin && t < tFar)) return false;
            const glm::dvec2& ua = m->tess.uv[I[3 * k]];
            const glm::dvec2& ub = m->tess.uv[I[3 * k + 1]];
            const glm::dvec2& uc = m->tess.uv[I[3 * k + 2]];
            const glm::dvec2 uv = (1 - b1 - b2) * ua + b1 * ub + b2 * uc;
            // The interpolated (u, v) in a hole of a trimmed surface: no hit, search on.
            if (!instance.surface->InTrim(uv.x, uv.y)) return false;
            tFar = t;
            hit->t = t;
            hit->uv = uv;
            hit->iterations = 0;
            hit->method = IdOf(scene::NurbsMethod::Mesh);
            found = true;
            return true;
        });
    }
    if (found) ++c.v[kHits];
    TallyBatch<kN>::Record(CounterKey(), options_.batchCounters, c, kNames, counters);
    return found;
}

}  // namespace nsc::render
