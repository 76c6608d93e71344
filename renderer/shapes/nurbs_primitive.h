// A NURBS patch as a primitive: bounds from its control hull, hits from a NURBS method.
//
// Design note. The primitive owns no intersection code: it forwards to the method chosen for
// secondary rays (renderer/methods/), which keeps one implementation per algorithm. Methods
// count what they do into per-thread MethodCounters; the renderer installs one counter map
// per worker with CounterScope and merges them (sums, so the order does not matter).
#pragma once

#include "renderer/methods/nurbs_method.h"
#include "renderer/shapes/primitive.h"

namespace nsc::shapes {

/// The counters of the calling thread (a scratch map when no scope is active).
render::MethodCounters& ThreadCounters();

/// Routes this thread's method counters into `target` while alive.
class CounterScope {
  public:
    explicit CounterScope(render::MethodCounters* target);
    ~CounterScope();
    CounterScope(const CounterScope&) = delete;
    CounterScope& operator=(const CounterScope&) = delete;

  private:
    render::MethodCounters* previous_;
};

class NurbsPrimitive : public Primitive {
  public:
    /// `instance` and `method` outlive the primitive; method may be null (never hit).
    NurbsPrimitive(const render::NurbsInstance* instance, const render::NurbsMethod* method,
                   const Material* material);

    Bounds3 WorldBounds() const override { return bounds_; }
    bool Intersect(const Ray& ray, double tMin, double tMax, SurfaceHit* hit) const override;
    bool IntersectQuery(const Ray& ray, double tMin, double tMax, const RayQuery& query,
                        SurfaceHit* hit) const override;
    void IntersectAll(const Ray& ray, double tMin, double tMax,
                      std::vector<SurfaceHit>& hits) const override;
    bool Inside(const glm::dvec3&) const override { return false; }  // a surface, not a solid
    bool IsNurbs() const override { return true; }
    const render::NurbsInstance& Instance() const { return *instance_; }

    /// The hit record for a method's answer (shared with the camera-ray path).
    SurfaceHit MakeHit(const Ray& ray, const render::NurbsHit& nh) const;

  private:
    const render::NurbsInstance* instance_;
    const render::NurbsMethod* method_;
    const Material* material_;
    Bounds3 bounds_;
    double errorBound_ = 0.0;  ///< see SurfaceHit::errorBound
};

}  // namespace nsc::shapes
