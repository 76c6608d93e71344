// Probe(): one camera ray through the same machinery as Render(), reported field by field.
#include <cmath>

#include "renderer/cameras/camera.h"
#include "renderer/render/image_light.h"
#include "renderer/render/integrator.h"
#include "renderer/render/render.h"
#include "renderer/render/scene_geometry.h"

namespace nsc::render {

ProbeResult Probe(const scene::Description& scene, const Options& options, double x, double y) {
    ProbeResult result;
    int width = std::max(1, options.width), height = std::max(1, options.height);
    scene::NurbsMethod cameraKind = ChooseMethod(options.cameraMethod, scene.settings.nurbsMethod);
    scene::NurbsMethod secondaryKind =
        ChooseMethod(options.secondaryMethod, scene.settings.secondaryMethod);
    std::map<std::string, std::uint64_t> buildCounters;
    SceneGeometry geometry;
    geometry.SetCameraSamplesPerPixel(options.StratifiedSamples());
    geometry.Build(scene, cameraKind, secondaryKind, width, height, buildCounters);
    result.cameraMethod = geometry.CameraMethodDescription();
    Integrator integrator(geometry, scene);

    MethodCounters counters;
    shapes::CounterScope scope(&counters);
    math::Ray ray = GenerateCameraRay(scene.camera, width, height, x, y);
    shapes::SurfaceHit hit;
    bool found;
    {
        TraceScope traceScope(&result.trace);  // the hit query only, not the shading after it
        found = integrator.PrimaryHit(ray, x, y, &hit);
    }
    if (found) {
        result.hit = true;
        result.t = hit.t;
        result.point = hit.p;
        result.geometricNormal = hit.ng;
        result.shadingNormal = hit.ns;
        result.objectIndex = hit.objectIndex;
        result.uv = hit.uv;
        result.iterations = hit.iterations;
        result.method = hit.method;
    }
    // The counters above belong to the hit query alone; shading adds its own rays after.
    geometry.FlushMethodCounters(counters);
    result.counters = counters;
    RayCounters rays;
    PrimaryResult shaded = integrator.TracePrimary(ray, x, y, rays);
    // Empty this thread's batched counters of the shading too: left behind, they would be
    // counted by the next method object that happens to get the same address (the next Probe).
    MethodCounters shadingCounters;
    geometry.FlushMethodCounters(shadingCounters);
    const Rgb c = ImageLight(shaded.color, scene.settings);
    result.r = c.x;
    result.g = c.y;
    result.b = c.z;
    result.alpha = shaded.alpha;
    return result;
}

}  // namespace nsc::render
