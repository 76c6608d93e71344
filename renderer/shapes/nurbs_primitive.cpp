#include "renderer/shapes/nurbs_primitive.h"

#include "renderer/math/transform.h"
#include "renderer/nurbs/surface.h"

namespace nsc::shapes {

namespace {
thread_local render::MethodCounters* tlsCounters = nullptr;
thread_local render::MethodCounters tlsScratch;
}  // namespace

render::MethodCounters& ThreadCounters() {
    return tlsCounters ? *tlsCounters : tlsScratch;
}

CounterScope::CounterScope(render::MethodCounters* target) : previous_(tlsCounters) {
    tlsCounters = target;
}
CounterScope::~CounterScope() {
    tlsCounters = previous_;
}

NurbsPrimitive::NurbsPrimitive(const render::NurbsInstance* instance,
                               const render::NurbsMethod* method, const Material* material)
    : instance_(instance), method_(method), material_(material) {
    if (instance_->surface && instance_->surface->Valid()) {
        nurbs::Bounds3 hull = instance_->surface->HullBounds();
        if (!hull.Empty()) {
            math::Transform xf(instance_->worldFromObject, instance_->objectFromWorld);
            bounds_ = xf(Bounds3(hull.lo, hull.hi));
            // Every method accepts a hit within 1e-7 of the NURBS bounds' diagonal of the
            // surface (seedmap's tolerance, the loosest); five times that clears the surface.
            errorBound_ = 5e-7 * glm::length(bounds_.max - bounds_.min);
        }
    }
}

SurfaceHit NurbsPrimitive::MakeHit(const Ray& ray, const render::NurbsHit& nh) const {
    SurfaceHit h;
    h.t = nh.t;
    h.p = ray.At(nh.t);
    glm::dvec3 n = instance_->surface->Normal(nh.uv.x, nh.uv.y);
    glm::dvec3 nw = glm::dvec3(glm::transpose(instance_->objectFromWorld) * glm::dvec4(n, 0.0));
    double len = glm::length(nw);
    h.ng = len > 0 ? nw / len : glm::dvec3(0, 0, 1);
    h.ns = h.ng;
    h.uv = nh.uv;
    h.objectIndex = instance_->objectIndex;
    h.material = material_;
    h.primitive = this;
    h.iterations = nh.iterations;
    h.method = nh.method;
    h.errorBound = errorBound_;
    return h;
}

bool NurbsPrimitive::Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const {
    if (!method_ || bounds_.Empty()) return false;
    render::NurbsHit nh;
    render::WorldRay wr{ray.origin, ray.direction};
    if (!method_->Intersect(*instance_, wr, tMin, tMax, &nh, ThreadCounters())) return false;
    if (!(nh.t > tMin && nh.t < tMax)) return false;
    *hit = MakeHit(ray, nh);
    return true;
}

bool NurbsPrimitive::IntersectQuery(const Ray& ray, double tMin, double tMax, const RayQuery& query,
                                    SurfaceHit* hit) const {
    if (!method_ || bounds_.Empty()) return false;
    render::NurbsHit nh;
    render::WorldRay wr{ray.origin, ray.direction};
    const glm::dvec2* startUv = query.start == this ? &query.startUv : nullptr;
    if (!method_->IntersectSecondary(*instance_, wr, tMin, tMax, startUv, query.anyHit, &nh,
                                     ThreadCounters()))
        return false;
    if (!(nh.t > tMin && nh.t < tMax)) return false;
    *hit = MakeHit(ray, nh);
    return true;
}

void NurbsPrimitive::IntersectAll(const Ray& ray, double tMin, double tMax,
                                  std::vector<SurfaceHit>& hits) const {
    // Methods answer the nearest hit; walk along the ray for the others. The step past each
    // hit is relative to the ray's scale so the same crossing is not found twice.
    double scale = math::MaxAbs(ray.origin) + 1e-300;
    double dlen = glm::length(ray.direction);
    for (int i = 0; i < 16; ++i) {
        SurfaceHit h;
        if (!Intersect(ray, tMin, tMax, &h)) return;
        hits.push_back(h);
        double step = 1e-9 * (scale + math::MaxAbs(h.p)) / (dlen > 0 ? dlen : 1);
        tMin = h.t + step;
    }
}

}  // namespace nsc::shapes
