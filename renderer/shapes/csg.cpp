#include "renderer/shapes/csg.h"

#include <algorithm>

namespace nsc::shapes {

CsgPrimitive::CsgPrimitive(Op op, std::vector<std::unique_ptr<Primitive>> children, bool inverse)
    : op_(op), children_(std::move(children)), inverse_(inverse) {
    Bounds3 infinite(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
    Bounds3 surfaces;
    for (const auto& c : children_) surfaces.Extend(c->WorldBounds());
    auto clip = [](Bounds3 a, const Bounds3& b) {
        a.min = glm::max(a.min, b.min);
        a.max = glm::min(a.max, b.max);
        return a;
    };
    if (op_ == Op::Union || op_ == Op::Merge) {
        for (const auto& c : children_) solidBounds_.Extend(c->SolidBounds());
        bounds_ = surfaces;
    } else if (op_ == Op::Intersection) {
        solidBounds_ = children_.empty() ? Bounds3() : infinite;
        for (const auto& c : children_) solidBounds_ = clip(solidBounds_, c->SolidBounds());
        bounds_ = clip(surfaces, solidBounds_);
    } else {  // difference: inside the first child, whose complement-partners are unbounded
        solidBounds_ = children_.empty() ? Bounds3() : children_[0]->SolidBounds();
        bounds_ = clip(surfaces, solidBounds_);
    }
    if (op_ != Op::Union && op_ != Op::Merge && solidBounds_.Empty())
        bounds_ = Bounds3();  // nothing kept
    if (inverse_) solidBounds_ = infinite;
}

bool CsgPrimitive::ChildInside(size_t i, const glm::dvec3& p) const {
    // A subtracted part is inverted as POV-Ray inverts it (its clips kept).
    return (op_ == Op::Difference && i > 0) ? children_[i]->InsideComplement(p)
                                            : children_[i]->Inside(p);
}

bool CsgPrimitive::Keep(size_t child, const glm::dvec3& p) const {
    switch (op_) {
        case Op::Union:
            return true;
        case Op::Merge:
            for (size_t j = 0; j < children_.size(); ++j)
                if (j != child && ChildInside(j, p)) return false;
            return true;
        case Op::Intersection:
        case Op::Difference:
            for (size_t j = 0; j < children_.size(); ++j)
                if (j != child && !ChildInside(j, p)) return false;
            return true;
    }
    return true;
}

void CsgPrimitive::IntersectAll(const Ray& ray, double tMin, double tMax,
                                std::vector<SurfaceHit>& hits) const {
    std::vector<SurfaceHit> childHits;
    for (size_t i = 0; i < children_.size(); ++i) {
        childHits.clear();
        children_[i]->IntersectAll(ray, tMin, tMax, childHits);
        bool complement = (op_ == Op::Difference && i > 0);
        for (SurfaceHit& h : childHits) {
            if (!Keep(i, h.p)) continue;
            if (complement != inverse_) {
                h.ng = -h.ng;
                h.ns = -h.ns;
            }
            hits.push_back(h);
        }
    }
}

bool CsgPrimitive::Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const {
    if (op_ == Op::Union && !inverse_) {
        // A union's nearest crossing is its children's nearest: no need to list them all.
        bool found = false;
        for (const auto& c : children_) {
            SurfaceHit h;
            if (c->Intersect(ray, tMin, tMax, &h)) {
                tMax = h.t;
                *hit = h;
                found = true;
            }
        }
        return found;
    }
    std::vector<SurfaceHit> hits;
    IntersectAll(ray, tMin, tMax, hits);
    if (hits.empty()) return false;
    auto best =
        std::min_element(hits.begin(), hits.end(),
                         [](const SurfaceHit& a, const SurfaceHit& b) { return a.t < b.t; });
    *hit = *best;
    return true;
}

bool CsgPrimitive::Inside(const glm::dvec3& p) const {
    return InsideAs(p, false);
}

bool CsgPrimitive::InsideComplement(const glm::dvec3& p) const {
    return InsideAs(p, true);
}

bool CsgPrimitive::InsideAs(const glm::dvec3& p, bool complement) const {
    // Turned inside out (inverse, or subtracted), POV-Ray inverts each part and swaps union
    // and intersection; with no clips below that is the plain complement.
    if (complement != inverse_) {
        if (op_ == Op::Union || op_ == Op::Merge) {
            for (size_t i = 0; i < children_.size(); ++i)
                if (!children_[i]->InsideComplement(p)) return false;
            return true;
        }
        if (children_.empty()) return true;
        for (size_t i = 0; i < children_.size(); ++i) {
            const bool out = (op_ == Op::Difference && i > 0) ? children_[i]->Inside(p)
                                                              : children_[i]->InsideComplement(p);
            if (out) return true;
        }
        return false;
    }
    bool in;
    if (op_ == Op::Union || op_ == Op::Merge) {
        in = false;
        for (size_t i = 0; i < children_.size() && !in; ++i) in = ChildInside(i, p);
    } else {
        in = !children_.empty();
        for (size_t i = 0; i < children_.size() && in; ++i) in = ChildInside(i, p);
    }
    return in;
}

}  // namespace nsc::shapes
