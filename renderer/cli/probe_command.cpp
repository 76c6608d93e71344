// nsc probe: what the camera ray through one pixel's centre hits, and how it was found.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace {

const char* KindName(render::TraceKind k) {
    using K = render::TraceKind;
    switch (k) {
        case K::Seed:
            return "seed";
        case K::Start:
            return "start";
        case K::Iteration:
            return "iteration";
        case K::Perturbation:
            return "perturbation";
        case K::Handover:
            return "handover";
        case K::Clamp:
            return "clamp";
        case K::End:
            return "end";
        case K::Rejected:
            return "rejected";
        case K::Trimmed:
            return "trimmed";
        case K::Fallback:
            return "fallback";
        case K::SilhouetteMiss:
            return "silhouette_miss";
        case K::NoMap:
            return "no_map";
        case K::ClipRoot:
            return "clip_root";
        case K::ClipSummary:
            return "clip_summary";
    }
    return "unknown";
}

const char* EndName(render::TraceEnd e) {
    using E = render::TraceEnd;
    switch (e) {
        case E::None:
            return "none";
        case E::Converged:
            return "converged";
        case E::OutOfRange:
            return "converged_out_of_range";
        case E::LeftDomain:
            return "left_domain";
        case E::MaxIterations:
            return "max_iterations";
        case E::Diverging:
            return "diverging";
        case E::Singular:
            return "singular";
        case E::BadStart:
            return "bad_start";
    }
    return "unknown";
}

// The trace as lines for a reader: one event a line, Newton steps numbered within their start.
void PrintTrace(const render::NewtonTrace& trace) {
    using K = render::TraceKind;
    if (trace.events.empty()) return;
    std::printf("trace\n");
    int step = 0;
    for (const render::TraceEvent& e : trace.events) {
        switch (e.kind) {
            case K::Seed:
                std::printf(
                    "  seed           pixel %d,%d (%s): object %d, u v %.9g %.9g, depth %.9g\n",
                    e.pixelX, e.pixelY, e.neighbour ? "neighbour" : "own", e.object, e.u, e.v, e.t);
                break;
            case K::Start:
                step = 0;
                std::printf(
                    "  start          object %d piece %d at u v %.17g %.17g, tolerance |F| < "
                    "%.3g\n",
                    e.object, e.piece, e.u, e.v, e.tolerance);
                break;
            case K::Iteration:
            case K::Perturbation:
                ++step;
                std::printf(
                    "  %-14s u v %.17g %.17g  F %.3e %.3e  |F| %.3e  det %.3e  step %.3e %.3e\n",
                    (std::string(e.kind == K::Iteration ? "iteration " : "perturbed ") +
                     std::to_string(step))
                        .c_str(),
                    e.u, e.v, e.f.x, e.f.y, e.residual, e.det, e.step.x, e.step.y);
                break;
            case K::Handover:
                std::printf("  handover       to piece %d at u v %.17g %.17g\n", e.piece, e.u, e.v);
                break;
            case K::Clamp:
                std::printf("  clamp          to the range edge at u v %.17g %.17g\n", e.u, e.v);
                break;
            case K::End:
                if (e.end == render::TraceEnd::Converged || e.end == render::TraceEnd::OutOfRange)
                    std::printf("  %-14s u v %.17g %.17g  |F| %.3e  t %.17g  (%d Newton step%s)\n",
                                EndName(e.end), e.u, e.v, e.residual, e.t, e.count,
                                e.count == 1 ? "" : "s");
                else
                    std::printf("  %-14s at u v %.17g %.17g  |F| %.3e\n", EndName(e.end), e.u, e.v,
                                e.residual);
                break;
            case K::Rejected:
                std::printf("  rejected       root at t %.17g lies deeper than the seed (a fold)\n",
                            e.t);
                break;
            case K::Trimmed:
                std::printf(
                    "  trimmed        root at u v %.17g %.17g, t %.17g lies in a hole of the "
                    "trim: no hit\n",
                    e.u, e.v, e.t);
                break;
            case K::Fallback:
                std::printf("  fallback       clip on object %d\n", e.object);
                break;
            case K::SilhouetteMiss:
                std::printf(
                    "  silhouette     no own seed, neighbour seeds failed on object %d: a miss\n",
                    e.object);
                break;
            case K::NoMap:
                std::printf("  no seed map    clip on every NURBS object\n");
                break;
            case K::ClipRoot:
                std::printf("  clip root      object %d u v %.17g %.17g  t %.17g  distance %.3e\n",
                            e.object, e.u, e.v, e.t, e.residual);
                break;
            case K::ClipSummary:
                std::printf(
                    "  clip           object %d: %d clipping/subdivision steps, %d roots%s\n",
                    e.object, e.count, e.roots, e.exhausted ? " (step limit reached)" : "");
                break;
        }
    }
}

std::string Num(double v) {
    if (!std::isfinite(v)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// "[a, b, ...]". Appended, not `"[" + ...`: GCC 12's -Wrestrict misreads that (bug 105329).
std::string List(std::initializer_list<double> values) {
    std::string s(1, '[');
    for (double v : values) {
        if (s.size() > 1) s += ", ";
        s += Num(v);
    }
    s += ']';
    return s;
}
std::string Vec(double a, double b) {
    return List({a, b});
}
std::string Vec(const glm::dvec3& v) {
    return List({v.x, v.y, v.z});
}

// Every field of every event is written, whatever its kind: a reader needs no schema per kind.
void PrintJson(const render::ProbeResult& p, int px, int py, const render::Options& options) {
    std::printf("{\n  \"pixel\": [%d, %d],\n  \"width\": %d,\n  \"height\": %d,\n", px, py,
                options.width, options.height);
    // Names and numbers only (CameraMethodChoice::Explain): nothing to escape.
    std::printf("  \"camera_method\": \"%s\",\n", p.cameraMethod.c_str());
    std::printf("  \"hit\": %s,\n", p.hit ? "true" : "false");
    if (p.hit) {
        std::printf("  \"object\": %d,\n  \"Z\": %s,\n  \"P\": %s,\n", p.objectIndex,
                    Num(p.t).c_str(), Vec(p.point).c_str());
        std::printf("  \"N_shading\": %s,\n  \"N_geometric\": %s,\n", Vec(p.shadingNormal).c_str(),
                    Vec(p.geometricNormal).c_str());
        if (p.method != render::MethodId::None)
            std::printf("  \"uv\": %s,\n  \"iterations\": %d,\n", Vec(p.uv.x, p.uv.y).c_str(),
                        p.iterations);
        std::printf("  \"method\": \"%s\",\n", render::NameOf(p.method).c_str());
    }
    std::printf("  \"colour\": %s,\n  \"alpha\": %s,\n", Vec({p.r, p.g, p.b}).c_str(),
                Num(p.alpha).c_str());
    std::printf("  \"counters\": {");
    const char* sep = "";
    for (const auto& [k, v] : p.counters) {
        std::printf("%s\n    \"%s\": %llu", sep, k.c_str(), static_cast<unsigned long long>(v));
        sep = ",";
    }
    std::printf("%s},\n  \"trace\": [", p.counters.empty() ? "" : "\n  ");
    sep = "";
    for (const render::TraceEvent& e : p.trace.events) {
        std::printf(
            "%s\n    {\"event\": \"%s\", \"end\": \"%s\", \"object\": %d, \"piece\": %d, "
            "\"pixel\": [%d, %d], \"neighbour\": %s, \"uv\": %s, \"F\": %s, "
            "\"residual\": %s, \"tolerance\": %s, \"det\": %s, \"step\": %s, \"t\": %s, "
            "\"count\": %d, \"roots\": %d, \"exhausted\": %s}",
            sep, KindName(e.kind), EndName(e.end), e.object, e.piece, e.pixelX, e.pixelY,
            e.neighbour ? "true" : "false", Vec(e.u, e.v).c_str(), Vec(e.f.x, e.f.y).c_str(),
            Num(e.residual).c_str(), Num(e.tolerance).c_str(), Num(e.det).c_str(),
            Vec(e.step.x, e.step.y).c_str(), Num(e.t).c_str(), e.count, e.roots,
            e.exhausted ? "true" : "false");
        sep = ",";
    }
    std::printf("%s]\n}\n", p.trace.events.empty() ? "" : "\n  ");
}

}  // namespace

int RunProbe(const Words& words) {
    render::Options options;
    int px = 0, py = 0;
    bool json = false;
    std::optional<scene::Description> scene;
    try {
        std::vector<std::string> valued = SceneValuedOptions();
        valued.insert(valued.end(), {"--pixel", "--nurbs-method", "--secondary-method"});
        Arguments args(words, valued, {"--help", "--json"}, SceneAliases());
        json = args.Has("--json");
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
                             std::to_string(options.width) + "x" + std::to_string(options.height) +
                             " image, not '" + *pixel + "'"};
        if (auto m = args.Value("--nurbs-method"))
            options.cameraMethod = ParseMethod("--nurbs-method", *m);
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
        return ReportRenderError(e);
    }
    if (json) {
        PrintJson(p, px, py, options);
        return kExitOk;
    }
    std::printf("pixel          %d,%d of %dx%d (ray through its centre)\n", px, py, options.width,
                options.height);
    if (!p.cameraMethod.empty()) std::printf("camera method  %s\n", p.cameraMethod.c_str());
    if (!p.hit) {
        std::printf("hit            no (background)\n");
    } else {
        std::printf("hit            object %d\n", p.objectIndex);
        std::printf("Z              %.17g\n", p.t);
        std::printf("P              %.17g %.17g %.17g\n", p.point.x, p.point.y, p.point.z);
        std::printf("N (shading)    %.17g %.17g %.17g\n", p.shadingNormal.x, p.shadingNormal.y,
                    p.shadingNormal.z);
        std::printf("N (geometric)  %.17g %.17g %.17g\n", p.geometricNormal.x, p.geometricNormal.y,
                    p.geometricNormal.z);
        if (p.method != render::MethodId::None) {
            std::printf("u v            %.17g %.17g\n", p.uv.x, p.uv.y);
            std::printf("iterations     %d\n", p.iterations);
        }
        std::printf("method         %s\n", render::NameOf(p.method).c_str());
    }
    std::printf("colour         %.6f %.6f %.6f (linear), alpha %.0f\n", p.r, p.g, p.b, p.alpha);
    if (!p.counters.empty()) {
        std::printf("counters\n");
        for (const auto& [k, v] : p.counters)
            std::printf("  %-28s %llu\n", k.c_str(), static_cast<unsigned long long>(v));
    }
    PrintTrace(p.trace);
    return kExitOk;
}

}  // namespace nsc::cli
