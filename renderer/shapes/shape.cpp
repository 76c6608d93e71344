#include "renderer/shapes/shape.h"

namespace nsc::shapes {

bool Shape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    // Left uninitialised: LocalHit's member initialisers would cost more than a plane's Hits,
    // and this runs for every camera and shadow ray that reaches a quadric. Hits writes what
    // it reports.
    union Slots {
        Slots() {}
        LocalHit hits[kMaxHits];
    } slots;
    LocalHit* const hits = slots.hits;
    int n = Hits(ray, tMin, tMax, hits, kMaxHits);
    int best = -1;
    for (int i = 0; i < n; ++i)
        if (best < 0 || hits[i].t < hits[best].t) best = i;
    if (best < 0) return false;
    *hit = hits[best];
    return true;
}

TransformedPrimitive::TransformedPrimitive(std::unique_ptr<Shape> shape,
                                           const math::Transform& worldFromObject,
                                           const Material* material, int objectIndex, bool inverse)
    : shape_(std::move(shape)),
      worldFromObject_(worldFromObject),
      material_(material),
      objectIndex_(objectIndex),
      inverse_(inverse) {
    worldBounds_ = worldFromObject_(shape_->ObjectBounds());
    shape_->SetWorldNormalMatrix(glm::transpose(glm::dmat3(worldFromObject_.Inverse())));
}

Bounds3 TransformedPrimitive::SolidBounds() const {
    if (inverse_) return Bounds3(glm::dvec3(-math::kInfinity), glm::dvec3(math::kInfinity));
    return worldBounds_;
}

SurfaceHit TransformedPrimitive::ToWorld(const Ray& worldRay, const LocalHit& local) const {
    SurfaceHit h;
    h.t = local.t;
    h.p = worldRay.At(local.t);
    glm::dvec3 ng = worldFromObject_.Normal(local.n);
    double len = glm::length(ng);
    h.ng = len > 0 ? ng / len : glm::dvec3(0, 0, 1);
    if (local.ns != glm::dvec3(0.0)) {
        glm::dvec3 ns = worldFromObject_.Normal(local.ns);
        double l2 = glm::length(ns);
        h.ns = l2 > 0 ? ns / l2 : h.ng;
    } else {
        h.ns = h.ng;
    }
    if (inverse_) {
        h.ng = -h.ng;
        h.ns = -h.ns;
    }
    h.uv = local.uv;
    h.objectIndex = objectIndex_;
    h.material = local.part >= 0 && static_cast<std::size_t>(local.part) < partMaterials_.size()
                     ? partMaterials_[local.part]
                     : material_;
    if (local.cornerPart[0] >= 0) {
        for (int k = 0; k < 3; ++k) {
            const int part = local.cornerPart[k];
            h.cornerMaterial[k] =
                part >= 0 && static_cast<std::size_t>(part) < partMaterials_.size()
                    ? partMaterials_[part]
                    : material_;
        }
        h.cornerWeight = local.cornerWeight;
    }
    h.primitive = this;
    return h;
}

bool TransformedPrimitive::Intersect(const Ray& ray, double tMin, double tMax,
                                     SurfaceHit* hit) const {
    if (!worldFromObject_.Valid()) return false;
    Ray local = worldFromObject_.IsIdentity() ? ray : worldFromObject_.Inverted()(ray);
    LocalHit lh;
    if (!shape_->Nearest(local, tMin, tMax, &lh)) return false;
    *hit = ToWorld(ray, lh);
    return true;
}

void TransformedPrimitive::IntersectAll(const Ray& ray, double tMin, double tMax,
                                        std::vector<SurfaceHit>& hits) const {
    if (!worldFromObject_.Valid()) return;
    Ray local = worldFromObject_.IsIdentity() ? ray : worldFromObject_.Inverted()(ray);
    constexpr int kMax = 64;
    LocalHit lh[kMax];
    int n = shape_->Hits(local, tMin, tMax, lh, kMax);
    for (int i = 0; i < n; ++i) hits.push_back(ToWorld(ray, lh[i]));
}

bool TransformedPrimitive::Inside(const glm::dvec3& worldPoint) const {
    if (!worldFromObject_.Valid()) return inverse_;
    glm::dvec3 p = worldFromObject_.IsIdentity()
                       ? worldPoint
                       : glm::dvec3(worldFromObject_.Inverse() * glm::dvec4(worldPoint, 1.0));
    return shape_->Inside(p) != inverse_;
}

}  // namespace nsc::shapes
