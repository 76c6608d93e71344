// Test-only helpers for the baseline methods' tests (martin, mesh): scenes of exact surfaces and
// the teapot, and an image comparison of any NurbsMethod against clip at a tight tolerance.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

#include "renderer/methods/clip_method.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/test_support.h"

namespace nsc::render::testing {

struct Scene {
    Scene() { surfaces.reserve(256); }  // instances point into surfaces: never reallocate
    std::vector<nurbs::Surface> surfaces;
    std::vector<NurbsInstance> instances;
    void Add(nurbs::Surface s) {
        if (surfaces.size() == surfaces.capacity()) throw std::length_error("test scene full");
        surfaces.push_back(std::move(s));
    }
    void Place(int surface, const glm::dmat4& worldFromObject) {
        NurbsInstance in;
        in.surface = &surfaces[surface];
        in.worldFromObject = worldFromObject;
        in.objectFromWorld = glm::inverse(worldFromObject);
        in.instanceIndex = int(instances.size());
        in.objectIndex = int(instances.size());
        instances.push_back(in);
    }
    double Diagonal() const {
        nurbs::Bounds3 all;
        for (const auto& in : instances) {
            const nurbs::Bounds3 b = in.surface->HullBounds();
            for (int c = 0; c < 8; ++c)
                all.Extend(
                    glm::dvec3(in.worldFromObject * glm::dvec4((c & 1) ? b.hi.x : b.lo.x,
                                                               (c & 2) ? b.hi.y : b.lo.y,
                                                               (c & 4) ? b.hi.z : b.lo.z, 1.0)));
        }
        return glm::length(all.Diagonal());
    }
};

inline glm::dmat4 Translate(glm::dvec3 t, double s = 1.0) {
    glm::dmat4 m(s);
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

inline scene::Camera LookAt(glm::dvec3 from, glm::dvec3 at, double angleScale = 1.0) {
    scene::Camera c;
    c.location = from;
    c.direction = glm::normalize(at - from);
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), c.direction));
    c.right = 1.33 * angleScale * right;
    c.up = angleScale * glm::normalize(glm::cross(c.direction, right));
    return c;
}

/// Newell's teapot (32 bicubic patches), rotated from z-up to y-up.
inline void AddTeapot(Scene* scene) {
    const int first = int(scene->surfaces.size());
    for (auto& s : nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teapot.txt")))
        scene->Add(std::move(s));
    glm::dmat4 m(1.0);
    m[1] = glm::dvec4(0, 0, 1, 0);
    m[2] = glm::dvec4(0, 1, 0, 0);
    for (int i = first; i < int(scene->surfaces.size()); ++i) scene->Place(i, m);
}

struct Answer {
    bool hit = false;
    int instance = -1;
    NurbsHit h;
};

/// Nearest hit over all instances (each method answers per instance).
inline Answer Nearest(const NurbsMethod& method, const std::vector<NurbsInstance>& instances,
                      const WorldRay& ray, MethodCounters& counters) {
    Answer a;
    double best = HUGE_VAL;
    for (const NurbsInstance& in : instances) {
        NurbsHit h;
        if (method.Intersect(in, ray, 1e-9, best, &h, counters) && h.t < best) {
            best = h.t;
            a.hit = true;
            a.instance = in.instanceIndex;
            a.h = h;
        }
    }
    return a;
}

struct Comparison {
    int pixels = 0, refHits = 0, hits = 0, silhouette = 0, disagreeAway = 0, disagreeSilhouette = 0;
    int pointBadAway = 0;        ///< agreeing hits away from silhouettes beyond `bound`
    double worstAway = 0;        ///< largest |p - p_clip| / diagonal away from silhouettes
    double worstUvAway = 0;      ///< largest |S(uv) - p| / diagonal away from silhouettes
    double worstFacingAway = 0;  ///< largest |p - p_clip| / diagonal at |cos| >= 0.3
};

/// Compares method against clip (paramTolerance 1e-11) on a W x H image through camera; hits
/// whose point is farther than bound × diagonal from clip's count as pointBad.
inline Comparison CompareImage(const Scene& scene, const NurbsMethod& method,
                               const scene::Camera& camera, int W, int H, double bound,
                               MethodCounters* counters) {
    ClipOptions tight;
    tight.paramTolerance = 1e-11;
    ClipMethod ref(tight);
    ref.Build(scene.instances);
    const CameraProjection proj(camera);
    const double diag = scene.Diagonal();
    std::vector<Answer> refs(std::size_t(W) * H);
    MethodCounters scratch;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            refs[x + y * W] =
                Nearest(ref, scene.instances, proj.RayThrough(x + 0.5, y + 0.5, W, H), scratch);
    Comparison out;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            ++out.pixels;
            const Answer& r = refs[x + y * W];
            if (r.hit) ++out.refHits;
            bool sil = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int qx = x + dx, qy = y + dy;
                    if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
                    const Answer& n = refs[qx + qy * W];
                    if (n.hit != r.hit || n.instance != r.instance) sil = true;
                    if (n.hit && r.hit && std::abs(n.h.t - r.h.t) > 0.02 * r.h.t) sil = true;
                }
            if (sil) ++out.silhouette;
            const WorldRay ray = proj.RayThrough(x + 0.5, y + 0.5, W, H);
            const Answer a = Nearest(method, scene.instances, ray, *counters);
            const glm::dvec3 p = ray.origin + a.h.t * ray.direction;
            const glm::dvec3 pr = ray.origin + r.h.t * ray.direction;
            // Another instance at the same point (a shared patch border) is agreement.
            const bool samePlace = a.hit && r.hit && glm::length(p - pr) <= bound * diag;
            if (a.hit != r.hit || (a.hit && a.instance != r.instance && !samePlace)) {
                (sil ? out.disagreeSilhouette : out.disagreeAway) += 1;
                continue;
            }
            if (!a.hit) continue;
            ++out.hits;
            if (sil) continue;
            const NurbsInstance& in = scene.instances[a.instance];
            const glm::dvec3 fromUv = glm::dvec3(
                in.worldFromObject * glm::dvec4(in.surface->Evaluate(a.h.uv.x, a.h.uv.y), 1));
            const double err = glm::length(p - pr) / diag;
            out.worstAway = std::max(out.worstAway, err);
            out.worstUvAway = std::max(out.worstUvAway, glm::length(p - fromUv) / diag);
            const nurbs::Surface& rs = *scene.instances[r.instance].surface;
            glm::dvec3 n = rs.Normal(r.h.uv.x, r.h.uv.y);
            n = glm::normalize(glm::dvec3(
                glm::transpose(scene.instances[r.instance].objectFromWorld) * glm::dvec4(n, 0)));
            if (std::abs(glm::dot(n, glm::normalize(ray.direction))) >= 0.3)
                out.worstFacingAway = std::max(out.worstFacingAway, err);
            if (err > bound) {
                ++out.pointBadAway;
                if (std::getenv("NSC_DEBUG_BASELINES"))
                    std::fprintf(
                        stderr, "bad %d,%d inst %d/%d uv %.6f %.6f ref %.6f %.6f t %.6f ref %.6f\n",
                        x, y, a.instance, r.instance, a.h.uv.x, a.h.uv.y, r.h.uv.x, r.h.uv.y, a.h.t,
                        r.h.t);
            }
        }
    return out;
}

/// Answers for a W x H image computed with `threads` threads (rows interleaved), in pixel order.
inline std::vector<Answer> RenderAnswers(const Scene& scene, const NurbsMethod& method,
                                         const scene::Camera& camera, int W, int H, int threads) {
    const CameraProjection proj(camera);
    std::vector<Answer> out(std::size_t(W) * H);
    auto work = [&](int t) {
        MethodCounters c;
        for (int y = t; y < H; y += threads)
            for (int x = 0; x < W; ++x)
                out[x + y * W] =
                    Nearest(method, scene.instances, proj.RayThrough(x + 0.5, y + 0.5, W, H), c);
        method.FlushCounters(c);
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
    for (auto& th : pool) th.join();
    return out;
}

}  // namespace nsc::render::testing
