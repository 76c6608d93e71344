#include "renderer/shapes/modified_primitive.h"

#include <algorithm>

namespace nsc::shapes {

namespace {

Bounds3 Clip(Bounds3 a, const Bounds3& b) {
    a.min = glm::max(a.min, b.min);
    a.max = glm::min(a.max, b.max);
    return a;
}

// The box of a list of objects as POV-Ray forms it for bounds and clips: the overlap of the
// boxes of those not inverted (an inverted one's solid is unbounded).
Bounds3 OverlapOf(const std::vector<std::unique_ptr<Primitive>>& objects) {
    Bounds3 box(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
    for (const auto& o : objects) box = Clip(box, o->SolidBounds());
    return box;
}

}  // namespace

double BoxVolume(const Bounds3& b) {
    if (b.Empty()) return 0.0;
    const glm::dvec3 d = b.Diagonal();
    return d.x * d.y * d.z;
}

ModifiedPrimitive::ModifiedPrimitive(std::unique_ptr<Primitive> inner, Modifiers modifiers)
    : inner_(std::move(inner)), m_(std::move(modifiers)) {
    bounds_ = inner_->WorldBounds();
    solidBounds_ = inner_->SolidBounds();
    // POV-Ray's Parse_Object_Mods: the bounds' box, then the clips', each replacing the
    // object's box where it is smaller. A ray that reaches the object meets a bound, so it
    // passes the bounds' box (what it meets of the object beyond still counts): that box is
    // the one the BVH holds the object by, as POV-Ray's bounding tree does.
    if (!m_.bounds.empty()) {
        const Bounds3 box = OverlapOf(m_.bounds);
        if (BoxVolume(box) < BoxVolume(bounds_)) bounds_ = box;
    }
    if (!m_.clips.empty()) {
        // Every kept crossing and every inside point lies inside all the clips: their box
        // holds them, and is the object's where it is smaller (so min_extent and max_extent
        // answer as POV-Ray's).
        const Bounds3 box = OverlapOf(m_.clips);
        if (BoxVolume(box) < BoxVolume(bounds_)) bounds_ = box;
        solidBounds_ = Clip(solidBounds_, box);
        if (bounds_.Empty()) bounds_ = Bounds3();
    }
}

bool ModifiedPrimitive::Visible(RayKind kind) const {
    if (kind == RayKind::Image && m_.noImage) return false;
    if (kind == RayKind::Reflected && m_.noReflection) return false;
    return true;
}

bool ModifiedPrimitive::Admits(const Ray& ray) const {
    for (const auto& b : m_.bounds) {
        SurfaceHit h;
        if (!b->Intersect(ray, 0.0, math::kInfinity, &h) && !b->Inside(ray.origin)) return false;
    }
    return true;
}

bool ModifiedPrimitive::InClips(const glm::dvec3& p) const {
    for (const auto& c : m_.clips)
        if (!c->Inside(p)) return false;
    return true;
}

bool ModifiedPrimitive::Nearest(const Ray& ray, double tMin, double tMax, const RayQuery* query,
                                SurfaceHit* hit) const {
    if (query && !Visible(query->kind)) return false;
    if (!Admits(ray)) return false;
    if (m_.clips.empty())
        return query ? inner_->IntersectQuery(ray, tMin, tMax, *query, hit)
                     : inner_->Intersect(ray, tMin, tMax, hit);
    // The nearest crossing may be clipped away: every crossing is judged.
    std::vector<SurfaceHit> hits;
    inner_->IntersectAll(ray, tMin, tMax, hits);
    const SurfaceHit* best = nullptr;
    for (const SurfaceHit& h : hits) {
        if (best && h.t >= best->t) continue;
        if (InClips(h.p)) best = &h;
    }
    if (!best) return false;
    *hit = *best;
    return true;
}

bool ModifiedPrimitive::Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const {
    return Nearest(ray, tMin, tMax, nullptr, hit);
}

bool ModifiedPrimitive::IntersectQuery(const Ray& ray, double tMin, double tMax,
                                       const RayQuery& query, SurfaceHit* hit) const {
    return Nearest(ray, tMin, tMax, &query, hit);
}

void ModifiedPrimitive::IntersectAll(const Ray& ray, double tMin, double tMax,
                                     std::vector<SurfaceHit>& hits) const {
    if (!Admits(ray)) return;
    if (m_.clips.empty()) {
        inner_->IntersectAll(ray, tMin, tMax, hits);
        return;
    }
    std::vector<SurfaceHit> all;
    inner_->IntersectAll(ray, tMin, tMax, all);
    for (const SurfaceHit& h : all)
        if (InClips(h.p)) hits.push_back(h);
}

bool ModifiedPrimitive::Inside(const glm::dvec3& p) const {
    return InClips(p) && inner_->Inside(p);
}

bool ModifiedPrimitive::InsideComplement(const glm::dvec3& p) const {
    return InClips(p) && inner_->InsideComplement(p);
}

}  // namespace nsc::shapes
