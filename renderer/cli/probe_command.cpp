// nsc probe: what the camera ray through one pixel's centre hits, and how it was found.
#include <cstdio>

#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace {

const char* MethodName(int id) {
    switch (id) {
        case 0: return "none";
        case 1: return "seedmap";
        case 2: return "clip";
        case 3: return "martin";
        case 4: return "mesh";
        case 5: return "seedmap, fell back to clip";
    }
    return "unknown";
}

}  // namespace

int RunProbe(const Words& words) {
    render::Options options;
    int px = 0, py = 0;
    std::optional<scene::Description> scene;
    try {
        std::vector<std::string> valued = SceneValuedOptions();
        valued.insert(valued.end(), {"--pixel", "--nurbs-method", "--secondary-method"});
        Arguments args(words, valued, {"--help"}, SceneAliases());
        if (args.Positionals().size() != 1)
            throw UsageError{args.Positionals().empty() ? "no scene file given"
                                                        : "more than one scene file given"};
        options.width = args.Int("--width", 1, 16384).value_or(800);
        options.height = args.Int("--height", 1, 16384).value_or(600);
        auto pixel = args.Value("--pixel");
        if (!pixel) throw UsageError{"no pixel given (--pixel X,Y)"};
        if (std::sscanf(pixel->c_str(), "%d,%d", &px, &py) != 2 || px < 0 || py < 0 ||
            px >= options.width || py >= options.height)
            throw UsageError{"option --pixel needs X,Y inside the " +
                             std::to_string(options.width) + "x" +
                             std::to_string(options.height) + " image, not '" + *pixel + "'"};
        if (auto m = args.Value("--nurbs-method")) options.cameraMethod = ParseMethod("--nurbs-method", *m);
        if (auto m = args.Value("--secondary-method"))
            options.secondaryMethod = ParseMethod("--secondary-method", *m);
        lang::Options langOptions = LangOptionsFrom(args, options.width, options.height);
        FramePlan plan = FramePlanFrom(args);
        SetFrame(langOptions, plan, plan.firstFrame);
        lang::Result r;
        scene = LoadScene(args.Positionals()[0], langOptions, &r);
        if (!scene) return r.errors > 0 ? kExitSceneError : kExitIo;
    } catch (const UsageError& e) {
        return UsageFailure("probe", e.message);
    }
    render::ProbeResult p;
    try {
        options.threads = 1;
        p = render::Probe(*scene, options, px + 0.5, py + 0.5);
    } catch (const render::RenderError& e) {
        std::fprintf(stderr, "nsc: error: %s\n", e.message.c_str());
        return kExitInternal;
    }
    std::printf("pixel          %d,%d of %dx%d (ray through its centre)\n", px, py, options.width,
                options.height);
    if (!p.hit) {
        std::printf("hit            no (background)\n");
    } else {
        std::printf("hit            object %d\n", p.objectIndex);
        std::printf("Z              %.17g\n", p.t);
        std::printf("P              %.17g %.17g %.17g\n", p.point.x, p.point.y, p.point.z);
        std::printf("N (shading)    %.17g %.17g %.17g\n", p.shadingNormal.x, p.shadingNormal.y,
                    p.shadingNormal.z);
        std::printf("N (geometric)  %.17g %.17g %.17g\n", p.geometricNormal.x,
                    p.geometricNormal.y, p.geometricNormal.z);
        if (p.method != 0) {
            std::printf("u v            %.17g %.17g\n", p.uv.x, p.uv.y);
            std::printf("iterations     %d\n", p.iterations);
        }
        std::printf("method         %s\n", MethodName(p.method));
    }
    std::printf("colour         %.6f %.6f %.6f (linear), alpha %.0f\n", p.r, p.g, p.b, p.alpha);
    if (!p.counters.empty()) {
        std::printf("counters\n");
        for (const auto& [k, v] : p.counters) std::printf("  %-28s %llu\n", k.c_str(),
                                                          static_cast<unsigned long long>(v));
    }
    return kExitOk;
}

}  // namespace nsc::cli
