#include "renderer/render/scene_queries.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "renderer/render/scene_geometry.h"
#include "renderer/texture/pattern.h"

namespace nsc::render {

namespace {

/// POV-Ray's stand-in for an unbounded extent (BOUND_HUGE / 2).
constexpr double kUnbounded = 1e10;

class GeometryQueries final : public scene::SceneQueries {
  public:
    Handle Add(const scene::Object& object) override {
        scene::Description one;
        one.objects.push_back(object);
        auto geometry = std::make_unique<SceneGeometry>();
        std::map<std::string, std::uint64_t> counters;
        // No camera: every ray is a secondary one, and clip intersects NURBS exactly.
        geometry->Build(one, scene::NurbsMethod::Clip, scene::NurbsMethod::Clip, 1, 1, counters);
        objects_.push_back(std::move(geometry));
        return static_cast<Handle>(objects_.size() - 1);
    }

    TraceHit Trace(Handle object, const glm::dvec3& origin, const glm::dvec3& direction) override {
        TraceHit answer;
        const double length = glm::length(direction);
        if (!(length > 0) || !std::isfinite(length)) return answer;
        math::Ray ray{origin, direction / length};
        // A ray that starts on the surface leaves it: crossings closer than this are its own.
        const double tMin = 1e-6 * std::max(1.0, math::MaxAbs(origin));
        shapes::SurfaceHit hit;
        // POV-Ray's trace() meets the object whatever its no_image or no_reflection.
        shapes::RayQuery query;
        query.kind = shapes::RayKind::Other;
        if (!objects_[object]->Intersect(ray, tMin, math::kInfinity, &hit, false, &query))
            return answer;
        answer.hit = true;
        answer.point = hit.p;
        answer.normal = hit.ng;  // out of the solid, as POV-Ray's trace() gives it
        return answer;
    }

    bool Inside(Handle object, const glm::dvec3& point) override {
        return objects_[object]->Inside(point);
    }

    void Extent(Handle object, glm::dvec3* lo, glm::dvec3* hi) override {
        const math::Bounds3 b = objects_[object]->WorldBounds();
        if (b.Empty()) {
            *lo = *hi = glm::dvec3(0.0);
            return;
        }
        *lo = glm::clamp(b.min, glm::dvec3(-kUnbounded), glm::dvec3(kUnbounded));
        *hi = glm::clamp(b.max, glm::dvec3(-kUnbounded), glm::dvec3(kUnbounded));
    }

    scene::Color EvalPigment(const scene::Pigment& pigment, const glm::dvec3& point) override {
        // POV-Ray's colours are single precision: a function gives the float values.
        const scene::Color c = texture::EvaluatePigment(pigment, point, 2);
        auto f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
        return {f(c.r), f(c.g), f(c.b), f(c.filter), f(c.transmit)};
    }

  private:
    std::vector<std::unique_ptr<SceneGeometry>> objects_;
};

}  // namespace

std::unique_ptr<scene::SceneQueries> MakeSceneQueries() {
    texture::RegisterPigmentFunctions();
    return std::make_unique<GeometryQueries>();
}

}  // namespace nsc::render
