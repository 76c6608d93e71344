// nsc validate: our NURBS surfaces against OpenSubdiv's limit surfaces, and the scene rendered
// with exact NURBS against the same scene with OpenSubdiv's reference meshes in their place.
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"
#include "renderer/image/image_data.h"
#include "renderer/nurbs/surface.h"
#include "renderer/render/render.h"
#include "renderer/validate/osd_module.h"

namespace nsc::cli {
namespace {

/// Every NURBS patch of the scene, top level and inside CSG, with a label for the table.
void ForEachPatch(std::vector<scene::Object>& objects, const std::string& prefix,
                  const std::function<void(scene::Object&, const std::string&)>& visit) {
    for (size_t i = 0; i < objects.size(); ++i) {
        const std::string label = prefix + std::to_string(i);
        if (std::holds_alternative<scene::NurbsPatch>(objects[i].shape)) {
            visit(objects[i], label);
        } else if (auto* csg = std::get_if<scene::Csg>(&objects[i].shape)) {
            ForEachPatch(csg->children, label + ".", visit);
        }
    }
}

/// The reference mesh as a scene mesh, with area-weighted vertex normals of its own (so the
/// reference owes nothing to our kernel).
scene::Mesh ToSceneMesh(const validate::ReferenceMesh& ref) {
    scene::Mesh m;
    m.vertices = ref.vertices;
    m.normals.assign(ref.vertices.size(), glm::dvec3(0));
    for (const auto& q : ref.quads) {
        const std::uint32_t tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
        for (const auto& t : tris) {
            glm::dvec3 n = glm::cross(ref.vertices[t[1]] - ref.vertices[t[0]],
                                      ref.vertices[t[2]] - ref.vertices[t[0]]);
            for (std::uint32_t k : t) m.normals[k] += n;
            m.indices.insert(m.indices.end(), {t[0], t[1], t[2]});
        }
    }
    for (glm::dvec3& n : m.normals) {
        double len = glm::length(n);
        n = len > 0 ? n / len : glm::dvec3(0, 0, 1);
    }
    return m;
}

const std::vector<float>* FindAov(const render::Image& img, const std::string& name) {
    for (const auto& [n, data] : img.aovs)
        if (n == name) return &data;
    return nullptr;
}

}  // namespace

int RunValidate(const Words& words) {
    int level = 4, width = 320, height = 240;
    std::optional<scene::Description> scene;
    try {
        std::vector<std::string> valued = SceneValuedOptions();
        valued.insert(valued.end(), {"--level", "--threads"});
        Arguments args(words, valued, {"--help"}, SceneAliases());
        if (args.Positionals().size() != 1)
            throw UsageError{args.Positionals().empty() ? "no scene file given"
                                                        : "more than one scene file given"};
        level = args.Int("--level", 0, 7).value_or(4);
        width = args.Int("--width", 1, 16384).value_or(width);
        height = args.Int("--height", 1, 16384).value_or(height);
        lang::Options options = LangOptionsFrom(args, width, height);
        FramePlan plan = FramePlanFrom(args);
        SetFrame(options, plan, plan.firstFrame);
        lang::Result r;
        scene = LoadScene(args.Positionals()[0], options, &r);
        if (!scene) return r.errors > 0 ? kExitSceneError : kExitIo;
    } catch (const UsageError& e) {
        return UsageFailure("validate", e.message);
    }

    const validate::OsdModule& osd = validate::LoadOsdModule();
    if (!osd.Loaded()) {
        std::fprintf(stderr, "nsc: error: %s\n", osd.error.c_str());
        return kExitInternal;
    }
    // 1. Surfaces against OpenSubdiv's limit evaluation and limit-projected meshes.
    scene::Description reference = *scene;
    int eligible = 0, ineligible = 0, failed = 0;
    std::printf("%-10s %-16s %5s %8s %12s %12s %10s  %s\n", "object", "kind", "nets", "samples",
                "eval dev", "mesh dev", "bound", "verdict");
    validate::ValidateOptions vo;
    vo.level = level;
    ForEachPatch(reference.objects, "", [&](scene::Object& object, const std::string& label) {
        const auto& patch = std::get<scene::NurbsPatch>(object.shape);
        nurbs::Surface surface(patch);
        validate::ValidationReport rep = osd.api->validateSurface(surface, vo);
        if (!rep.eligible) {
            ++ineligible;
            std::printf("%-10s %-16s %5s %8s %12s %12s %10s  skipped: %s\n", label.c_str(),
                        osd.api->eligibilityName(rep.eligibility), "-", "-", "-", "-", "-",
                        rep.reason.c_str());
            return;
        }
        ++eligible;
        if (!rep.passed) ++failed;
        std::printf("%-10s %-16s %5d %8zu %12.3e %12.3e %10.1e  %s\n", label.c_str(),
                    osd.api->eligibilityName(rep.eligibility), rep.nets, rep.samples,
                    rep.maxEvalDeviation, rep.maxMeshDeviation, rep.bound,
                    rep.passed ? "PASS" : "FAIL");
        object.shape = ToSceneMesh(rep.mesh);
    });
    std::printf("\n%d eligible surfaces (%d over their bound), %d ineligible\n", eligible, failed,
                ineligible);
    if (eligible == 0) {
        std::printf("no surface OpenSubdiv can represent: nothing to compare\n");
        return kExitOk;
    }

    // 2. The scene rendered both ways: image and depth differences.
    render::Options ro;
    ro.width = width;
    ro.height = height;
    ro.wantAovs = true;
    render::Image exact, meshed;
    try {
        exact = render::Render(*scene, ro);
        meshed = render::Render(reference, ro);
    } catch (const render::RenderError& e) {
        return ReportRenderError(e);
    }
    const size_t n = static_cast<size_t>(width) * height;
    const std::vector<float>* za = FindAov(exact, "Z");
    const std::vector<float>* zb = FindAov(meshed, "Z");
    size_t hitMiss = 0, both = 0;
    double maxDepth = 0, sumDepth = 0, maxColour = 0, sumColour = 0;
    for (size_t i = 0; i < n; ++i) {
        const bool ha = exact.rgba[4 * i + 3] > 0, hb = meshed.rgba[4 * i + 3] > 0;
        if (ha != hb) ++hitMiss;
        if (ha && hb && za && zb) {
            double d = std::abs(double((*za)[i]) - double((*zb)[i]));
            maxDepth = std::max(maxDepth, d);
            sumDepth += d;
            ++both;
        }
        for (int c = 0; c < 3; ++c) {
            double d = std::abs(int(image::LinearToSrgb8(exact.rgba[4 * i + c])) -
                                int(image::LinearToSrgb8(meshed.rgba[4 * i + c]))) /
                       255.0;
            maxColour = std::max(maxColour, d);
            sumColour += d;
        }
    }
    std::printf("\nrender %dx%d, exact NURBS vs OpenSubdiv level-%d meshes:\n", width, height,
                level);
    std::printf("  hit/miss disagreements   %zu pixels (%.3f%%)\n", hitMiss, 100.0 * hitMiss / n);
    std::printf("  depth difference         max %.3e, mean %.3e (over %zu pixels both hit)\n",
                maxDepth, both ? sumDepth / both : 0.0, both);
    std::printf("  colour difference (sRGB) max %.4f, mean %.6f\n", maxColour,
                sumColour / (3.0 * n));
    return failed ? kExitTestFailed : kExitOk;
}

}  // namespace nsc::cli
