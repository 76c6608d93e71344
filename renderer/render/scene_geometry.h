// Everything intersectable that Render() builds from a scene description.
//
// Design note. Top-level objects become Primitives (CSG trees keep their children); bounded
// ones go into one SAH BVH, unbounded ones (planes, CSG containing them, inverses) are tested
// one by one beside it. NURBS patches become NurbsInstances served by two methods: the
// secondary method answers every ray through NurbsPrimitives in the BVH; the camera method
// (when the build has one) answers camera rays for top-level patches by pixel, and those
// patches are then skipped by the BVH for camera rays. A camera-ray choice without a per-pixel
// path (clip) serves the same patches per instance. Unavailable methods throw RenderError.
// Top-level NURBS instances come first, so an instance index below CameraInstanceCount() is one the
// camera method serves.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/accel/bvh.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/methods/seedmap/light_seed_map.h"
#include "renderer/render/camera_method_choice.h"
#include "renderer/render/render.h"
#include "renderer/shapes/nurbs_primitive.h"
#include "renderer/shapes/primitive.h"
#include "renderer/shapes/shape.h"

namespace nsc::nurbs {
class Surface;
}

namespace nsc::render {

/// The method for a role: the command line's choice when it made one, else the scene's.
inline scene::NurbsMethod ChooseMethod(scene::NurbsMethod option, scene::NurbsMethod setting) {
    return option != scene::NurbsMethod::Default ? option : setting;
}

class SceneGeometry {
  public:
    SceneGeometry();
    ~SceneGeometry();
    SceneGeometry(const SceneGeometry&) = delete;
    SceneGeometry& operator=(const SceneGeometry&) = delete;

    /// Resident memory Build may bring the process to (0: none); past it Build throws a
    /// RenderError with overBudget set, naming the largest NURBS object, before it builds.
    void SetMemoryBudget(std::int64_t bytes) { memoryBudget_ = bytes; }
    /// Camera samples per pixel the renderer will take: what `auto` weighs the seed map's
    /// per-sample saving by (1 unless set).
    void SetCameraSamplesPerPixel(double samples) { cameraSamplesPerPixel_ = samples; }
    /// The camera-ray method's name, with `auto`'s reasons; empty without camera-ray NURBS.
    std::string CameraMethodDescription() const;
    /// What `auto` (a Default camera method) predicted and chose; null when it chose nothing
    /// (an explicit method, or no camera-ray NURBS).
    const CameraMethodChoice* AutoChoice() const { return autoChoice_ ? &*autoChoice_ : nullptr; }

    /// Builds primitives, NURBS methods and the BVH. Invalid pieces (singular transforms,
    /// invalid NURBS) are skipped and counted in `counters` ("render.skipped_*"). `parameters`
    /// (null: the defaults) configures both methods (`nsc bench` sweeps).
    void Build(const scene::Description& scene, scene::NurbsMethod cameraKind,
               scene::NurbsMethod secondaryKind, int width, int height,
               std::map<std::string, std::uint64_t>& counters,
               const MethodParameters* parameters = nullptr, bool deferCameraMap = false);

    /// With deferCameraMap, Build() leaves the camera method's per-image preprocessing (the
    /// seed map: OpenGL start-up, tessellation, rasterisation) to this call, so a renderer can
    /// trace the tiles no camera-ray NURBS can reach (OutsideCameraNurbs) meanwhile. Call it
    /// once, before any IntersectCameraNurbs inside the region; without deferral a no-op.
    void BuildCameraMap();

    /// True when the camera ray through image position (x, y) cannot meet a NURBS instance the
    /// camera method serves: (x, y) lies in a pixel (off the image: the nearest edge pixel)
    /// that no such instance's screen coverage touches (the projection of its world box,
    /// widened by a few pixels: the seed map's neighbour seeds reach one pixel beyond its
    /// tessellated outline). IntersectCameraNurbs answers these positions with a miss without
    /// asking the method, before and after BuildCameraMap, at every thread count.
    bool OutsideCameraNurbs(double x, double y) const {
        if (x < cameraRect_[0] || x >= cameraRect_[2] || y < cameraRect_[1] || y >= cameraRect_[3])
            return true;
        if (cameraCover_.empty()) return false;
        // Clamped first (x, y >= 0 then, where truncation is floor).
        const int px = int(std::clamp(std::isfinite(x) ? x : 0.0, 0.0, width_ - 1.0));
        const int py = int(std::clamp(std::isfinite(y) ? y : 0.0, 0.0, height_ - 1.0));
        return cameraCover_[std::size_t(py) * width_ + px] == 0;
    }
    /// True when every position of [x0, x1) x [y0, y1) is OutsideCameraNurbs.
    bool RegionOutsideCameraNurbs(double x0, double y0, double x1, double y1) const;
    /// True when every sample position of pixel (x, y), [x, x + 1] x [y, y + 1] with its far
    /// edges (a jittered offset may round up to 1), is OutsideCameraNurbs: the renderer may
    /// trace that pixel before BuildCameraMap.
    bool PixelOutsideCameraNurbs(int x, int y) const;
    /// Whether BuildCameraMap still has work to do.
    bool CameraMapPending() const { return pendingCamera_ != nullptr; }

    /// Nearest hit in (tMin, tMax). With skipCameraNurbs, top-level NURBS served by the camera
    /// method are ignored (the caller asks the camera method for them). `start`, for a
    /// secondary ray, names the hit it leaves (shapes::RayQuery; its anyHit is ignored here).
    bool Intersect(const math::Ray& ray, double tMin, double tMax, shapes::SurfaceHit* hit,
                   bool skipCameraNurbs = false, const shapes::RayQuery* start = nullptr) const;

    /// What a light's shadow-ray seed map (methods/seedmap/light_seed_map.h) said about a
    /// shadow ray: blocked by an opaque NURBS occluder, or (narrowed) which top-level NURBS
    /// instances alone can lie on the segment, for Occluded to ask; neither: ask everything.
    struct LightMapVerdict {
        bool blocked = false, narrowed = false;
        LightKeep keep;
    };
    /// What an any-hit query along a shadow ray found.
    enum class Occlusion { Clear, Blocked, Undecided };
    /// Any-hit query for shadow rays: Blocked as soon as a surface in (tMin, tMax) satisfies
    /// `blocks(hit)` (an opaque one: the light is zero whatever else lies on the segment),
    /// Clear when no surface at all lies there, Undecided when only surfaces that do not block
    /// were met (no_shadow, filtering: the caller walks the segment with Intersect). Each
    /// primitive reports a hit of its own (any one: query.anyHit); the traversal stops at the
    /// first blocking one. `start` names the hit the ray leaves, as for Intersect.
    /// With `only` narrowed, the top-level NURBS instances outside its list are not asked.
    template <typename Blocks>
    Occlusion Occluded(const math::Ray& ray, double tMin, double tMax, Blocks&& blocks,
                       const shapes::RayQuery* start = nullptr,
                       const LightMapVerdict* only = nullptr) const {
        bool any = false;
        double far = tMax;
        shapes::RayQuery query;
        if (start) query = *start;
        query.anyHit = true;
        auto test = [&](const shapes::Primitive* p) {
            if (only && only->narrowed && p->IsNurbs() && LightMapExcludes(*only, p)) return false;
            shapes::SurfaceHit h;
            if (!p->IntersectQuery(ray, tMin, tMax, query, &h)) return false;
            any = true;
            return static_cast<bool>(blocks(h));
        };
        if (bvh_.Traverse(
                ray, tMin, far, [&](std::uint32_t i, double&) { return test(bounded_[i]); },
                /*stopAtFirst=*/true))
            return Occlusion::Blocked;
        for (const shapes::Primitive* p : unbounded_)
            if (test(p)) return Occlusion::Blocked;
        return any ? Occlusion::Undecided : Occlusion::Clear;
    }

    /// For `--secondary-method seedmap`: asks light `light`'s map about the shadow ray over
    /// (tMin, tMax) leaving `start`; `blocks` is the caller's opaque test, as for Occluded.
    template <typename Blocks>
    LightMapVerdict AskLightMap(std::size_t light, const math::Ray& ray, double tMin, double tMax,
                                Blocks&& blocks, const shapes::RayQuery* start) const {
        LightMapVerdict v;
        if (light >= lightMaps_.size() || !lightMaps_[light]) return v;
        int k = -1;
        NurbsHit nh;
        switch (QueryLightMap(light, ray, tMin, tMax, start, &k, &nh, &v.keep)) {
            case LightAnswer::Blocked:
                v.blocked = blocks(nurbsPrimitives_[std::size_t(k)]->MakeHit(ray, nh));
                if (!v.blocked) CountLightMapNotOpaque();
                break;
            case LightAnswer::Narrowed:
                v.narrowed = true;
                break;
            case LightAnswer::Unknown:
                break;
        }
        return v;
    }
    /// Whether light `light` has a shadow-ray seed map.
    bool HasLightMap(std::size_t light) const {
        return light < lightMaps_.size() && lightMaps_[light] != nullptr;
    }

    /// Whether camera rays ask IntersectCameraNurbs for top-level NURBS (a camera method, or
    /// a different plain method chosen for camera rays).
    bool HasCameraNurbs() const {
        return cameraMethod_ != nullptr || cameraPlainMethod_ != nullptr;
    }
    /// Camera-ray NURBS hit for image position (x, y) turned into a hit record.
    bool IntersectCameraNurbs(double x, double y, const math::Ray& ray, double tMin, double tMax,
                              shapes::SurfaceHit* hit) const;

    size_t PrimitiveCount() const { return primitives_.size(); }
    size_t UnboundedCount() const { return unbounded_.size(); }
    size_t NurbsCount() const { return instances_.size(); }
    const accel::Bvh& Bvh() const { return bvh_; }
    const char* SecondaryMethodName() const;
    /// Adds the calling thread's batched method counters to `counters` (call per tile).
    void FlushMethodCounters(MethodCounters& counters) const;
    const char* CameraMethodName() const;
    /// Named build phases in seconds (e.g. "build.camera_method" for the seed map).
    const std::map<std::string, double>& BuildTimings() const { return timings_; }
    /// Messages for the user from building (e.g. no seed map: camera rays fall back to clip).
    const std::vector<std::string>& Warnings() const { return warnings_; }
    /// Messages the shapes have for the user once the render is done (each said once).
    std::vector<std::string> AfterRenderWarnings() const;
    /// The union of the top-level objects' world boxes (infinite where one is unbounded).
    math::Bounds3 WorldBounds() const;
    /// True when `p` lies inside some top-level object.
    bool Inside(const glm::dvec3& p) const;
    /// True when `p` lies inside some top-level object that is not hollow (where POV-Ray
    /// draws no fog).
    bool InsideSolid(const glm::dvec3& p) const;

  private:
    std::unique_ptr<shapes::Primitive> MakePrimitive(
        const scene::Object& object, int objectIndex, bool parentNoShadow, bool topLevel,
        std::map<std::string, std::uint64_t>& counters);
    /// The object's own primitive, before its modifiers (clipped_by, ...) wrap it.
    std::unique_ptr<shapes::Primitive> MakeShapePrimitive(
        const scene::Object& object, int objectIndex, bool parentNoShadow, bool topLevel,
        std::map<std::string, std::uint64_t>& counters);
    const shapes::Material* AddMaterial(const scene::Object& object, bool noShadow);
    void ComputeCameraRect(const scene::Camera& camera, int width, int height);
    void BuildLightMaps(const scene::Description& scene, int width, int height);
    LightAnswer QueryLightMap(std::size_t light, const math::Ray& ray, double tMin, double tMax,
                              const shapes::RayQuery* start, int* instance, NurbsHit* hit,
                              LightKeep* keep) const;
    bool LightMapExcludes(const LightMapVerdict& v, const shapes::Primitive* nurbs) const;
    void CountLightMapNotOpaque() const;

    std::vector<std::unique_ptr<shapes::Material>> materials_;
    std::vector<std::unique_ptr<shapes::Primitive>> primitives_;
    std::vector<const shapes::Primitive*> solids_;  ///< the primitives not hollow
    std::vector<const shapes::Primitive*> bounded_, unbounded_;
    accel::Bvh bvh_;
    // The bounded primitives other than the NURBS the camera method serves, for camera rays.
    std::vector<const shapes::Primitive*> nonCameraBounded_;
    accel::Bvh nonCameraBvh_;

    // NURBS: surfaces, instances (top-level first), the primitives serving them.
    std::vector<std::unique_ptr<nurbs::Surface>> surfaces_;
    std::vector<NurbsInstance> instances_;
    std::vector<const shapes::NurbsPrimitive*> nurbsPrimitives_;  // by instance index
    size_t cameraInstanceCount_ = 0;
    std::unique_ptr<NurbsMethod> secondaryMethod_;
    std::unique_ptr<NurbsMethod> cameraOwner_;
    const CameraNurbsMethod* cameraMethod_ = nullptr;
    const NurbsMethod* cameraPlainMethod_ = nullptr;
    accel::Bvh cameraNurbsBvh_;  // over top-level instances, for cameraPlainMethod_
    CameraNurbsMethod* pendingCamera_ = nullptr;  // BuildForCamera still to run (deferred)
    std::int64_t memoryBudget_ = 0;
    void CheckMemoryBudget(const std::vector<std::pair<const scene::Object*, int>>& nurbs,
                           scene::NurbsMethod cameraKind, scene::NurbsMethod secondaryKind) const;
    const scene::Camera* camera_ = nullptr;
    int width_ = 0, height_ = 0;
    /// x0, y0, x1, y1 in pixels of OutsideCameraNurbs; the whole plane until computed.
    double cameraRect_[4] = {-HUGE_VAL, -HUGE_VAL, HUGE_VAL, HUGE_VAL};
    /// Per pixel, 1 where some served instance's widened screen coverage (the convex hull of
    /// its projected box) touches it: inside cameraRect_ only their union can be met, a much
    /// smaller area for models of many patches. Empty when not computed (then cameraRect_
    /// alone decides).
    std::vector<std::uint8_t> cameraCover_;
    std::map<const scene::Object*, size_t> instanceOf_;
    double cameraSamplesPerPixel_ = 1;
    bool glStartup_ = false;  ///< this Build began the seed map's OpenGL start-up
    std::optional<CameraMethodChoice> autoChoice_;
    /// Top-level NURBS instances without modifiers (the first of instances_): the light maps'.
    size_t topInstanceCount_ = 0;
    std::vector<std::unique_ptr<LightSeedMap>> lightMaps_;  ///< by light index; null: none
    std::map<std::string, double> timings_;
    std::vector<std::string> warnings_;
    std::vector<const shapes::Shape*> reportingShapes_;  ///< those with AfterRenderWarning
};

}  // namespace nsc::render
