#include "renderer/render/scene_geometry.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "renderer/cameras/camera.h"
#include "renderer/methods/seedmap/camera_projection.h"
#include "renderer/methods/seedmap/seed_rasterizer.h"
#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/surface.h"
#include "renderer/parallel/parallel.h"
#include "renderer/render/resident_memory.h"
#include "renderer/shapes/csg.h"
#include "renderer/shapes/modified_primitive.h"
#include "renderer/shapes/shape_factory.h"

namespace nsc::render {

namespace {

using shapes::Primitive;

// Whether the object has modifiers the primitive wrapper applies (ModifiedPrimitive).
bool HasModifiers(const scene::Object& o) {
    return !o.clippedBy.empty() || (!o.boundedBy.empty() && !o.boundedByDropped) || o.noImage ||
           o.noReflection;
}

void CollectNurbs(const scene::Object& o, bool topLevel, int objectIndex,
                  std::vector<std::pair<const scene::Object*, int>>& top,
                  std::vector<std::pair<const scene::Object*, int>>& nested) {
    // A patch the modifiers change is served through its wrapper, not by the camera method.
    if (std::holds_alternative<scene::NurbsPatch>(o.shape)) {
        (topLevel && !HasModifiers(o) ? top : nested).push_back({&o, objectIndex});
    } else if (const auto* csg = std::get_if<scene::Csg>(&o.shape)) {
        for (const auto& c : csg->children) CollectNurbs(c, false, objectIndex, top, nested);
    }
    for (const auto& c : o.clippedBy) CollectNurbs(c, false, objectIndex, top, nested);
    for (const auto& c : o.boundedBy) CollectNurbs(c, false, objectIndex, top, nested);
}

/// \brief An object the renderer treats as top level, with what it inherits from its groups.
struct TopItem {
    const scene::Object* object;
    int objectIndex;
    bool noShadow;
};

// A union that is not inverted only groups its children (POV-Ray: a union's one meaning beyond
// grouping is for inside tests, which matter only below intersection or difference). Its
// children are therefore top level for the renderer: in the top-level BVH each on its own, and
// its NURBS patches served by the camera method (the seed map) like any top-level patch.
void Flatten(const scene::Object& o, int objectIndex, bool noShadow, std::vector<TopItem>& out) {
    const auto* csg = std::get_if<scene::Csg>(&o.shape);
    // POV-Ray splits no clipped union, nor a bounded one (Link_To_Frame).
    if (csg && csg->op == scene::Csg::Op::Union && !o.inverse && o.clippedBy.empty() &&
        o.boundedBy.empty()) {
        for (const auto& c : csg->children) Flatten(c, objectIndex, noShadow || o.noShadow, out);
        return;
    }
    out.push_back({&o, objectIndex, noShadow});
}

std::unique_ptr<NurbsMethod> MakeMethod(scene::NurbsMethod kind, bool camera,
                                        const MethodParameters* parameters) {
    // Methods count into fixed per-thread fields and add them to the string-keyed counters
    // only when flushed (per tile): a map update per ray cost seedmap ~14 % of its time.
    MethodParameters params = parameters ? *parameters : MethodParameters{};
    params.batchCounters = true;
    auto method = CreateNurbsMethod(kind, camera, params);
    if (!method)
        throw RenderError{std::string("NURBS method '") + scene::NameOf(kind) +
                          "' is not available" +
                          (camera ? " for camera rays" : " for secondary rays")};
    return method;
}

}  // namespace

void SceneGeometry::CheckMemoryBudget(
    const std::vector<std::pair<const scene::Object*, int>>& nurbs, scene::NurbsMethod cameraKind,
    scene::NurbsMethod secondaryKind) const {
    using K = scene::NurbsMethod;
    if (cameraKind == K::Default) cameraKind = K::SeedMap;
    if (secondaryKind == K::Default) secondaryKind = K::Clip;
    double total = 0, largest = 0;
    std::size_t largestIndex = 0;
    for (std::size_t i = 0; i < instances_.size(); ++i) {
        if (!instances_[i].surface) continue;
        const nurbs::Surface& s = *instances_[i].surface;
        const double pieces = double(s.BreaksU().size() - 1) * double(s.BreaksV().size() - 1);
        double bytes = pieces * double(BuildBytesPerPiece(secondaryKind));
        if (i < cameraInstanceCount_) bytes += pieces * double(BuildBytesPerPiece(cameraKind));
        total += bytes;
        if (bytes > largest) largest = bytes, largestIndex = i;
    }
    // Only what the NURBS methods will build is this check's business: memory already in use
    // is the evaluator's (lang checks the same budget as it grows).
    if (total <= 0) return;
    const double resident = double(ProcessResidentBytes());
    if (resident + total <= double(memoryBudget_)) return;
    const scene::Object& big = *nurbs[largestIndex].first;
    const nurbs::Surface& s = *instances_[largestIndex].surface;
    RenderError e;
    e.overBudget = true;
    e.source = big.source;
    e.message =
        "this NURBS surface (" + std::to_string(s.BreaksU().size() - 1) + " x " +
        std::to_string(s.BreaksV().size() - 1) + " Bezier pieces) needs about " +
        FormatMiB(largest) + " to build for rendering" +
        (total > largest ? " (all the scene's NURBS " + FormatMiB(total) + ")" : std::string()) +
        ", with " + FormatMiB(resident) + " in use: over the memory budget of " +
        FormatMiB(double(memoryBudget_)) + " (--max-memory)";
    throw e;
}

SceneGeometry::SceneGeometry() = default;
SceneGeometry::~SceneGeometry() {
    // A build that threw before its map leaves the start-up running: not past this object.
    if (glStartup_) SeedRasterizer::WaitForStartup();
}

const shapes::Material* SceneGeometry::AddMaterial(const scene::Object& object, bool noShadow) {
    auto m = std::make_unique<shapes::Material>();
    m->texture = object.texture;
    m->interiorTexture = object.interiorTexture;
    m->interior = object.interior;
    m->noShadow = noShadow;
    m->hollow = object.hollow;
    m->doubleIlluminate = object.doubleIlluminate;
    m->uvMapping = object.uvMapping;
    materials_.push_back(std::move(m));
    return materials_.back().get();
}

std::unique_ptr<Primitive> SceneGeometry::MakePrimitive(
    const scene::Object& object, int objectIndex, bool parentNoShadow, bool topLevel,
    std::map<std::string, std::uint64_t>& counters) {
    std::unique_ptr<Primitive> p =
        MakeShapePrimitive(object, objectIndex, parentNoShadow, topLevel, counters);
    if (!p || !HasModifiers(object)) return p;
    shapes::ModifiedPrimitive::Modifiers m;
    m.noImage = object.noImage;
    m.noReflection = object.noReflection;
    // Bounds POV-Ray dropped as unnecessary change nothing (measured: a sphere bounded by a
    // smaller box is drawn whole).
    static const std::vector<scene::Object> kNone;
    for (const auto* list :
         {&object.clippedBy, object.boundedByDropped ? &kNone : &object.boundedBy}) {
        for (const scene::Object& o : *list) {
            auto part = MakePrimitive(o, objectIndex, false, false, counters);
            if (!part) {
                // Without one of its clips or bounds the object would be drawn otherwise.
                counters["render.skipped_objects"]++;
                return nullptr;
            }
            (list == &object.clippedBy ? m.clips : m.bounds).push_back(std::move(part));
        }
    }
    return std::make_unique<shapes::ModifiedPrimitive>(std::move(p), std::move(m));
}

std::unique_ptr<Primitive> SceneGeometry::MakeShapePrimitive(
    const scene::Object& object, int objectIndex, bool parentNoShadow, bool topLevel,
    std::map<std::string, std::uint64_t>& counters) {
    bool noShadow = parentNoShadow || object.noShadow;
    if (const auto* csg = std::get_if<scene::Csg>(&object.shape)) {
        std::vector<std::unique_ptr<Primitive>> children;
        for (const auto& c : csg->children) {
            auto p = MakePrimitive(c, objectIndex, noShadow, false, counters);
            if (p)
                children.push_back(std::move(p));
            else if (csg->op != scene::Csg::Op::Union && csg->op != scene::Csg::Op::Merge) {
                // A missing child would change what intersection/difference keep: drop the
                // whole object rather than render something else.
                counters["render.skipped_objects"]++;
                return nullptr;
            }
        }
        return std::make_unique<shapes::CsgPrimitive>(csg->op, std::move(children), object.inverse);
    }
    const shapes::Material* material = AddMaterial(object, noShadow);
    if (std::holds_alternative<scene::NurbsPatch>(object.shape)) {
        auto it = instanceOf_.find(&object);
        size_t index = it == instanceOf_.end() ? instances_.size() : it->second;
        if (index >= instances_.size() || !instances_[index].surface) {
            counters["render.skipped_nurbs"]++;
            return nullptr;
        }
        auto p = std::make_unique<shapes::NurbsPrimitive>(&instances_[index],
                                                          secondaryMethod_.get(), material);
        nurbsPrimitives_[index] = p.get();
        (void)topLevel;
        return p;
    }
    math::Transform xf(object.worldFromObject);
    if (!xf.Valid()) {
        counters["render.skipped_objects"]++;
        return nullptr;
    }
    std::unique_ptr<shapes::Shape> shape = shapes::CreateShape(object.shape);
    if (!shape) return nullptr;
    // POV-Ray asks only the scene's top-level objects for their messages after the render
    // (an isosurface in a difference says nothing).
    if (topLevel && std::holds_alternative<scene::Isosurface>(object.shape))
        reportingShapes_.push_back(shape.get());
    auto primitive = std::make_unique<shapes::TransformedPrimitive>(std::move(shape), xf, material,
                                                                    objectIndex, object.inverse);
    // A mesh's faces with textures of their own: the object's material with that texture.
    if (const auto* mesh = std::get_if<scene::Mesh>(&object.shape);
        mesh && !mesh->textures.empty()) {
        std::vector<const shapes::Material*> parts;
        for (const scene::Texture& t : mesh->textures) {
            scene::Object part;
            part.texture = t;
            part.interior = object.interior;
            part.hollow = object.hollow;
            part.doubleIlluminate = object.doubleIlluminate;
            part.uvMapping = object.uvMapping;
            parts.push_back(AddMaterial(part, noShadow));
        }
        primitive->SetPartMaterials(std::move(parts));
    }
    return primitive;
}

void SceneGeometry::Build(const scene::Description& scene, scene::NurbsMethod cameraKind,
                          scene::NurbsMethod secondaryKind, int width, int height,
                          std::map<std::string, std::uint64_t>& counters,
                          const MethodParameters* parameters, bool deferCameraMap) {
    // 1. NURBS surfaces and instances, top-level ones first.
    std::vector<TopItem> items;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        Flatten(scene.objects[i], static_cast<int>(i), false, items);
    std::vector<std::pair<const scene::Object*, int>> top, nested;
    for (const TopItem& item : items)
        CollectNurbs(*item.object, true, item.objectIndex, top, nested);
    // Only a camera whose rays a rasteriser can project (perspective, orthographic, without
    // camera normal or focal blur) has a camera-ray method: the seed map draws the NURBS
    // through that projection. For every other camera no instance is the camera method's
    // (none is built, none counted in the memory budget): its rays meet the NURBS through the
    // secondary method, like any other ray.
    cameraInstanceCount_ = CameraRaysProjectable(scene.camera) ? top.size() : 0;
    topInstanceCount_ = top.size();
    std::vector<std::pair<const scene::Object*, int>> all = top;
    all.insert(all.end(), nested.begin(), nested.end());
    instances_.resize(all.size());
    nurbsPrimitives_.assign(all.size(), nullptr);
    for (size_t i = 0; i < all.size(); ++i) {
        const scene::Object& o = *all[i].first;
        math::Transform xf(o.worldFromObject);
        NurbsInstance& inst = instances_[i];
        inst.objectIndex = all[i].second;
        inst.instanceIndex = static_cast<int>(i);
        instanceOf_[&o] = i;
        if (!xf.Valid()) continue;
        try {
            surfaces_.push_back(
                std::make_unique<nurbs::Surface>(std::get<scene::NurbsPatch>(o.shape)));
        } catch (const std::exception&) {
            continue;  // counted as skipped when its primitive is made
        }
        inst.surface = surfaces_.back().get();
        inst.worldFromObject = xf.Matrix();
        inst.objectFromWorld = xf.Inverse();
    }
    if (cameraKind == scene::NurbsMethod::Default && cameraInstanceCount_ > 0) {
        autoChoice_ = ChooseCameraMethod(
            scene.camera, std::span<const NurbsInstance>(instances_.data(), cameraInstanceCount_),
            width, height, cameraSamplesPerPixel_);
        cameraKind = autoChoice_->kind;
        counters["auto.covered_pixels"] = std::uint64_t(autoChoice_->coveredPixels);
        counters["auto.chose_seedmap"] = cameraKind == scene::NurbsMethod::SeedMap ? 1 : 0;
    }
    if (memoryBudget_ > 0) CheckMemoryBudget(all, cameraKind, secondaryKind);
    // A seed map will be drawn: its OpenGL start-up runs beside the rest of the build (none
    // is begun when a pooled context waits, e.g. an animation's later frames).
    glStartup_ = cameraKind == scene::NurbsMethod::SeedMap && cameraInstanceCount_ > 0 &&
                 width > 0 && height > 0 && SeedRasterizer::BeginStartup();
    if (!instances_.empty()) {
        secondaryMethod_ = MakeMethod(secondaryKind, false, parameters);
        if (cameraInstanceCount_ > 0) cameraOwner_ = MakeMethod(cameraKind, true, parameters);
        double secondarySeconds = 0, cameraSeconds = 0;
        auto buildSecondary = [&] {
            auto t0 = std::chrono::steady_clock::now();
            secondaryMethod_->Build(instances_);
            secondarySeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        };
        auto buildCamera = [&] {
            if (!cameraOwner_) return;
            auto t1 = std::chrono::steady_clock::now();
            cameraOwner_->Build(
                std::span<const NurbsInstance>(instances_.data(), cameraInstanceCount_));
            cameraSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        };
        // The two builds read the instances and write only their own method: with a second
        // thread to spare (the caller defers the map because it renders with more than one),
        // they run side by side, off the serial start of the render.
        parallel::RunBeside(deferCameraMap && cameraOwner_, buildSecondary, buildCamera);
        timings_["build.secondary_method"] = secondarySeconds;
        if (cameraOwner_) {
            timings_["build.camera_method"] = cameraSeconds;
            if (auto* cm = dynamic_cast<CameraNurbsMethod*>(cameraOwner_.get())) {
                cameraMethod_ = cm;
                pendingCamera_ = cm;  // BuildForCamera: in BuildCameraMap, now or deferred
                camera_ = &scene.camera;
                width_ = width, height_ = height;
            } else {
                // A method without a per-pixel path (e.g. clip) answers camera rays per
                // instance, through a BVH of the top-level patches.
                cameraPlainMethod_ = cameraOwner_.get();
                cameraOwner_->ReportTimings(timings_);
                if (std::string w = cameraOwner_->Warning(); !w.empty()) warnings_.push_back(w);
            }
        }
    }

    // 2. Primitives, in object order.
    for (const TopItem& item : items) {
        auto p = MakePrimitive(*item.object, item.objectIndex, item.noShadow, true, counters);
        if (!p) continue;
        if (!item.object->hollow) solids_.push_back(p.get());
        primitives_.push_back(std::move(p));
    }

    // 3. The top-level BVH over bounded primitives.
    std::vector<math::Bounds3> bounds;
    for (const auto& p : primitives_) {
        math::Bounds3 b = p->WorldBounds();
        if (b.Empty()) continue;  // e.g. an intersection of disjoint solids: never hit
        if (b.Finite()) {
            bounded_.push_back(p.get());
            bounds.push_back(b);
        } else {
            unbounded_.push_back(p.get());
        }
    }
    bvh_.Build(bounds, 2);
    // Camera rays skip the NURBS the camera method serves: a BVH without them, so those rays
    // do not walk the patches' boxes only to skip them (a plane under a patch model: most of
    // the camera rays' scene traversal).
    if (cameraMethod_ || cameraPlainMethod_) {
        std::vector<math::Bounds3> rest;
        for (std::size_t i = 0; i < bounded_.size(); ++i) {
            const Primitive* p = bounded_[i];
            if (p->IsNurbs() &&
                static_cast<const shapes::NurbsPrimitive*>(p)->Instance().instanceIndex <
                    static_cast<int>(cameraInstanceCount_))
                continue;
            nonCameraBounded_.push_back(p);
            rest.push_back(bounds[i]);
        }
        nonCameraBvh_.Build(rest, 2);
    }
    if (cameraMethod_) ComputeCameraRect(scene.camera, width, height);
    if (secondaryKind == scene::NurbsMethod::SeedMap) BuildLightMaps(scene, width, height);
    if (pendingCamera_ && !deferCameraMap) BuildCameraMap();
    if (cameraPlainMethod_) {
        std::vector<math::Bounds3> nb(cameraInstanceCount_);
        for (size_t i = 0; i < cameraInstanceCount_; ++i)
            if (nurbsPrimitives_[i]) nb[i] = nurbsPrimitives_[i]->WorldBounds();
        cameraNurbsBvh_.Build(nb, 2);
    }
}

std::string SceneGeometry::CameraMethodDescription() const {
    if (const CameraMethodChoice* c = AutoChoice()) return c->Explain();
    return cameraOwner_ ? cameraOwner_->Name() : "";
}

void SceneGeometry::BuildCameraMap() {
    if (!pendingCamera_) return;
    CameraNurbsMethod* cm = pendingCamera_;
    pendingCamera_ = nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    cm->BuildForCamera(*camera_, width_, height_);
    timings_["build.camera_method"] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cm->ReportTimings(timings_);  // seedmap: gl_load, gl_context, raster, ...
    // The map took the start-up's pooled context: the context's cost is the start-up's.
    if (glStartup_) timings_["seedmap.gl_context"] = SeedRasterizer::StartupCreateSeconds();
    if (std::string w = cm->Warning(); !w.empty()) warnings_.push_back(w);
}

void SceneGeometry::BuildLightMaps(const scene::Description& scene, int width, int height) {
    const auto* newton = dynamic_cast<const SeedMapMethod*>(secondaryMethod_.get());
    if (!newton || topInstanceCount_ == 0) return;
    const auto t0 = std::chrono::steady_clock::now();
    const std::span<const NurbsInstance> top(instances_.data(), topInstanceCount_);
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (size_t i = 0; i < topInstanceCount_; ++i)
        if (nurbsPrimitives_[i]) {
            const math::Bounds3 b = nurbsPrimitives_[i]->WorldBounds();
            if (!b.Empty()) lo = glm::min(lo, b.min), hi = glm::max(hi, b.max);
        }
    lightMaps_.resize(scene.lights.size());
    // One rasteriser for every light; destroyed, its context is the camera map's next.
    std::unique_ptr<SeedRasterizer> rasterizer;
    std::string error;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const scene::Light& light = scene.lights[i];
        // A point light or spotlight casting shadows from one point: area lights' samples,
        // parallel lights and projected_through keep clip.
        if ((light.kind != scene::Light::Kind::Point && light.kind != scene::Light::Kind::Spot) ||
            light.parallel || light.area || light.shadowless || light.projectedThrough)
            continue;
        if (!rasterizer) {
            rasterizer = SeedRasterizer::Create(&error);
            timings_["lightmap.gl_context"] += rasterizer ? rasterizer->CreateSeconds() : 0.0;
            if (!rasterizer) {
                warnings_.push_back("lightmap: no OpenGL seed map (" +
                                    (error.empty() ? std::string("unavailable") : error) +
                                    "); shadow rays use clip");
                break;
            }
        }
        LightSeedMapOptions options;
        options.batchCounters = true;
        options.size =
            LightSeedMap::ChooseSize(scene.camera, width, height, light.position, lo, hi);
        // Beyond the cone no shadow ray is cast (POV-Ray's spline is 0 past falloff); a face
        // the map leaves out only sends its rays to clip.
        double spotCos = -2;
        if (light.kind == scene::Light::Kind::Spot) {
            const double half = std::min(90.0, std::max(light.radius, light.falloff));
            spotCos = std::cos(half * M_PI / 180.0);
        }
        auto map = std::make_unique<LightSeedMap>(*newton, top, options);
        if (!map->Build(light.position, light.pointAt - light.position, spotCos, *rasterizer,
                        &error)) {
            warnings_.push_back("lightmap: " + error + "; shadow rays use clip");
            continue;
        }
        timings_["lightmap.tessellate"] += map->TessellateSeconds();
        timings_["lightmap.raster"] += map->RasterSeconds();
        lightMaps_[i] = std::move(map);
    }
    timings_["lightmap.build"] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

LightAnswer SceneGeometry::QueryLightMap(std::size_t light, const math::Ray& ray, double tMin,
                                         double tMax, const shapes::RayQuery* start, int* instance,
                                         NurbsHit* hit, LightKeep* keep) const {
    int startInstance = -1;
    if (start && start->start && start->start->IsNurbs())
        startInstance =
            static_cast<const shapes::NurbsPrimitive*>(start->start)->Instance().instanceIndex;
    const LightAnswer answer =
        lightMaps_[light]->Query(WorldRay{ray.origin, ray.direction}, tMin, tMax, startInstance,
                                 instance, hit, keep, shapes::ThreadCounters());
    // The map's instance k is instances_[k]: its list is the top-level ones.
    if (answer == LightAnswer::Blocked &&
        !(*instance >= 0 && std::size_t(*instance) < topInstanceCount_ &&
          nurbsPrimitives_[std::size_t(*instance)]))
        return LightAnswer::Unknown;
    return answer;
}

bool SceneGeometry::LightMapExcludes(const LightMapVerdict& v,
                                     const shapes::Primitive* nurbs) const {
    const int k = static_cast<const shapes::NurbsPrimitive*>(nurbs)->Instance().instanceIndex;
    return k >= 0 && std::size_t(k) < topInstanceCount_ && !v.keep.Holds(k);
}

void SceneGeometry::CountLightMapNotOpaque() const {
    MethodCounters& c = shapes::ThreadCounters();
    ++c["lightmap.not_opaque"];
    ++c["lightmap.fallbacks"];
}

void SceneGeometry::ComputeCameraRect(const scene::Camera& camera, int width, int height) {
    // The projection of a box holds the projection of everything inside it only when the whole
    // box lies in front of a perspective camera; otherwise the rectangle stays the whole plane.
    // A seed-map pixel holds an id only when its centre is inside a projected tessellation
    // triangle (surface points: inside the box), and the method looks at the 3x3 neighbourhood
    // of the pixel holding a sample; 3 pixels of margin cover that and any rounding.
    constexpr double kMarginPixels = 3.0;
    const CameraProjection projection(camera);
    if (!projection.Valid()) return;
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    std::vector<std::array<glm::dvec2, 8>> corners;  // per instance, the box's corners in pixels
    for (size_t i = 0; i < cameraInstanceCount_; ++i) {
        if (!nurbsPrimitives_[i]) continue;  // IntersectCameraNurbs never reports it
        const math::Bounds3 b = nurbsPrimitives_[i]->WorldBounds();
        if (b.Empty()) continue;
        if (!b.Finite()) return;
        std::array<glm::dvec2, 8>& xy8 = corners.emplace_back();
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y,
                               (c & 4) ? b.max.z : b.min.z);
            const glm::dvec3 q = projection.ToCamera(p);
            if (!projection.Orthographic() && !(q.z > 0)) return;
            const glm::dvec2 xy = projection.ImageOf(q, width, height);
            if (!std::isfinite(xy.x) || !std::isfinite(xy.y)) return;
            xy8[c] = xy;
            lo[0] = std::min(lo[0], xy.x), lo[1] = std::min(lo[1], xy.y);
            hi[0] = std::max(hi[0], xy.x), hi[1] = std::max(hi[1], xy.y);
        }
    }
    if (lo[0] > hi[0]) {  // no box at all: no camera ray can meet a served instance
        cameraRect_[0] = cameraRect_[1] = cameraRect_[2] = cameraRect_[3] = 0;
        return;
    }
    cameraRect_[0] = lo[0] - kMarginPixels, cameraRect_[1] = lo[1] - kMarginPixels;
    cameraRect_[2] = hi[0] + kMarginPixels, cameraRect_[3] = hi[1] + kMarginPixels;
    // The pixels within kMarginPixels (in x and in y) of some instance's projected box, the
    // convex hull of its 8 projected corners: a sample at (x, y) lies in pixel (floor x,
    // floor y), which is marked when (x, y) is that near the hull. Per pixel row Y the hull's
    // points with y in [Y - m, Y + 1 + m] span an x range; the pixels of that range widened by
    // m are marked. The range is found on the 28 segments between corners: the hull's edges
    // are among them and the others lie inside it. Positions off the image are looked up at
    // the nearest edge pixel (OutsideCameraNurbs clamps), so the first and last rows' slabs
    // reach to infinity and x ranges are clamped, not dropped, at the image's sides.
    constexpr std::size_t kMaxCoverPixels = std::size_t(1) << 26;
    if (width <= 0 || height <= 0 || std::size_t(width) * std::size_t(height) > kMaxCoverPixels)
        return;
    // Far beyond the image (a box corner almost in the camera's plane) the interpolation below
    // would round by more than the margin (from about 1e15 pixels): then the rectangle alone
    // decides.
    constexpr double kMaxPixels = 1e12;
    for (const std::array<glm::dvec2, 8>& xy8 : corners)
        for (const glm::dvec2& p : xy8)
            if (!(std::abs(p.x) < kMaxPixels && std::abs(p.y) < kMaxPixels)) return;
    cameraCover_.assign(std::size_t(width) * height, 0);
    const double m = kMarginPixels;
    for (const std::array<glm::dvec2, 8>& xy8 : corners) {
        double yLo = HUGE_VAL, yHi = -HUGE_VAL;
        for (const glm::dvec2& p : xy8) yLo = std::min(yLo, p.y), yHi = std::max(yHi, p.y);
        const int rowLo = int(std::floor(std::clamp(yLo - m, 0.0, height - 1.0)));
        const int rowHi = int(std::floor(std::clamp(yHi + m, 0.0, height - 1.0)));
        for (int row = rowLo; row <= rowHi; ++row) {
            const double s0 = row == 0 ? -HUGE_VAL : row - m;  // the slab
            const double s1 = row == height - 1 ? HUGE_VAL : row + 1 + m;
            double xLo = HUGE_VAL, xHi = -HUGE_VAL;
            for (int a = 0; a < 8; ++a)
                for (int b = a + 1; b < 8; ++b) {
                    glm::dvec2 p = xy8[a], q = xy8[b];
                    if (p.y > q.y) std::swap(p, q);
                    if (q.y < s0 || p.y > s1) continue;
                    // The part of segment pq inside the slab, by its end points' x.
                    auto xAt = [&](double y) {
                        return q.y > p.y ? p.x + (q.x - p.x) * ((y - p.y) / (q.y - p.y)) : p.x;
                    };
                    const double xa = p.y >= s0 ? p.x : xAt(s0), xb = q.y <= s1 ? q.x : xAt(s1);
                    xLo = std::min({xLo, xa, xb}), xHi = std::max({xHi, xa, xb});
                }
            if (!(xLo <= xHi)) continue;  // the hull does not reach this row's slab
            const int x0 = int(std::floor(std::clamp(xLo - m, 0.0, width - 1.0)));
            const int x1 = int(std::floor(std::clamp(xHi + m, 0.0, width - 1.0)));
            std::fill_n(cameraCover_.begin() + std::ptrdiff_t(std::size_t(row) * width + x0),
                        x1 - x0 + 1, std::uint8_t(1));
        }
    }
}

bool SceneGeometry::RegionOutsideCameraNurbs(double x0, double y0, double x1, double y1) const {
    if (x1 <= cameraRect_[0] || x0 >= cameraRect_[2] || y1 <= cameraRect_[1] ||
        y0 >= cameraRect_[3])
        return true;
    if (cameraCover_.empty() || !(x0 < x1) || !(y0 < y1)) return false;
    // The pixels OutsideCameraNurbs looks up for positions of the region (its far edges
    // excluded; positions off the image at the nearest edge pixel).
    const int px0 = int(std::floor(std::clamp(x0, 0.0, width_ - 1.0)));
    const int py0 = int(std::floor(std::clamp(y0, 0.0, height_ - 1.0)));
    const int px1 = std::max(px0, int(std::ceil(std::clamp(x1, 0.0, double(width_)))) - 1);
    const int py1 = std::max(py0, int(std::ceil(std::clamp(y1, 0.0, double(height_)))) - 1);
    for (int y = py0; y <= py1; ++y)
        for (int x = px0; x <= px1; ++x)
            if (cameraCover_[std::size_t(y) * width_ + x]) return false;
    return true;
}

bool SceneGeometry::PixelOutsideCameraNurbs(int x, int y) const {
    return RegionOutsideCameraNurbs(x, y, x + 1.5, y + 1.5);
}

bool SceneGeometry::Intersect(const math::Ray& ray, double tMin, double tMax,
                              shapes::SurfaceHit* hit, bool skipCameraNurbs,
                              const shapes::RayQuery* start) const {
    shapes::RayQuery query;
    if (start) query = *start;
    query.anyHit = false;
    bool found = false;
    const bool skip =
        skipCameraNurbs && (cameraMethod_ != nullptr || cameraPlainMethod_ != nullptr);
    const accel::Bvh& bvh = skip ? nonCameraBvh_ : bvh_;
    const std::vector<const Primitive*>& bounded = skip ? nonCameraBounded_ : bounded_;
    // Unbounded primitives (planes, quadrics, polys) first: a bounded surface must then be
    // strictly nearer to replace one, so where a box's face lies on a plane the plane is seen, as
    // in POV-Ray, which gives ties to its infinite objects. Their hit also shortens the walk.
    for (const Primitive* p : unbounded_) {
        shapes::SurfaceHit h;
        if (p->IntersectQuery(ray, tMin, tMax, query, &h)) {
            tMax = h.t;
            *hit = h;
            found = true;
        }
    }
    bvh.Traverse(ray, tMin, tMax, [&](std::uint32_t i, double& tFar) {
        const Primitive* p = bounded[i];
        shapes::SurfaceHit h;
        if (!p->IntersectQuery(ray, tMin, tFar, query, &h)) return false;
        tFar = h.t;
        *hit = h;
        found = true;
        return true;
    });
    return found;
}

bool SceneGeometry::IntersectCameraNurbs(double x, double y, const math::Ray& ray, double tMin,
                                         double tMax, shapes::SurfaceHit* hit) const {
    if (cameraPlainMethod_) {
        bool found = false;
        WorldRay wr{ray.origin, ray.direction};
        cameraNurbsBvh_.Traverse(ray, tMin, tMax, [&](std::uint32_t i, double& tFar) {
            NurbsHit nh;
            if (!nurbsPrimitives_[i] ||
                !cameraPlainMethod_->Intersect(instances_[i], wr, tMin, tFar, &nh,
                                               shapes::ThreadCounters()) ||
                !(nh.t > tMin && nh.t < tFar))
                return false;
            tFar = nh.t;
            *hit = nurbsPrimitives_[i]->MakeHit(ray, nh);
            found = true;
            return true;
        });
        return found;
    }
    if (!cameraMethod_ || OutsideCameraNurbs(x, y)) return false;
    int instance = -1;
    NurbsHit nh;
    if (!cameraMethod_->IntersectCamera(x, y, WorldRay{ray.origin, ray.direction}, tMin, tMax,
                                        &instance, &nh, shapes::ThreadCounters()))
        return false;
    if (instance < 0 || instance >= static_cast<int>(cameraInstanceCount_) ||
        !nurbsPrimitives_[instance])
        return false;
    if (!(nh.t > tMin && nh.t < tMax)) return false;
    *hit = nurbsPrimitives_[instance]->MakeHit(ray, nh);
    return true;
}

void SceneGeometry::FlushMethodCounters(MethodCounters& counters) const {
    if (secondaryMethod_) secondaryMethod_->FlushCounters(counters);
    if (cameraOwner_) cameraOwner_->FlushCounters(counters);
    for (const auto& map : lightMaps_)
        if (map) map->FlushCounters(counters);
}

const char* SceneGeometry::SecondaryMethodName() const {
    return secondaryMethod_ ? secondaryMethod_->Name() : "none";
}
const char* SceneGeometry::CameraMethodName() const {
    return cameraOwner_ ? cameraOwner_->Name() : "none";
}

math::Bounds3 SceneGeometry::WorldBounds() const {
    math::Bounds3 all;
    for (const auto& p : primitives_) all.Extend(p->WorldBounds());
    return all;
}

std::vector<std::string> SceneGeometry::AfterRenderWarnings() const {
    std::vector<std::string> out;
    for (const shapes::Shape* s : reportingShapes_)
        if (std::string w = s->AfterRenderWarning();
            !w.empty() && std::find(out.begin(), out.end(), w) == out.end())
            out.push_back(std::move(w));
    return out;
}

bool SceneGeometry::InsideSolid(const glm::dvec3& p) const {
    for (const shapes::Primitive* prim : solids_) {
        const math::Bounds3 b = prim->WorldBounds();
        if (b.Finite() && !b.Contains(p)) continue;
        if (prim->Inside(p)) return true;
    }
    return false;
}

bool SceneGeometry::Inside(const glm::dvec3& p) const {
    for (const auto& prim : primitives_)
        if (prim->Inside(p)) return true;
    return false;
}

}  // namespace nsc::render
