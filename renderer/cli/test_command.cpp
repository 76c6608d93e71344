// nsc test: golden-image regression tests over a folder of scenes (golden_test.h).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/frame_output.h"
#include "renderer/cli/golden_cases.h"
#include "renderer/cli/scene_options.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/image_io.h"
#include "renderer/image/oiio_loader.h"
#include "renderer/image/png_writer.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace fs = std::filesystem;
namespace {

enum class Verdict { Pass, Warn, Fail, Updated, Error };

const char* VerdictName(Verdict v) {
    switch (v) {
        case Verdict::Pass:
            return "PASS";
        case Verdict::Warn:
            return "WARN";
        case Verdict::Fail:
            return "FAIL";
        case Verdict::Updated:
            return "UPDATED";
        case Verdict::Error:
            return "ERROR";
    }
    return "?";
}

struct CaseOutcome {
    Verdict verdict = Verdict::Error;
    NscCompareResult cmp{};
    std::string note;
};

/// Renders one case to 8-bit sRGB in memory. Empty on failure (diagnostics already printed).
bool RenderCase(const GoldenCase& c, int threads, std::vector<unsigned char>* rgb, int* w, int* h,
                std::string* note) {
    std::vector<std::string> valued = SceneValuedOptions();
    valued.insert(valued.end(), {"--spp", "--nurbs-method", "--secondary-method"});
    Arguments args(c.args, valued, {}, SceneAliases());
    render::Options options;
    options.width = args.Int("--width", 1, 16384).value_or(320);
    options.height = args.Int("--height", 1, 16384).value_or(240);
    options.samplesPerPixel = args.Int("--spp", 1, 4096).value_or(1);
    options.threads = threads;
    if (auto m = args.Value("--nurbs-method"))
        options.cameraMethod = ParseMethod("--nurbs-method", *m);
    if (auto m = args.Value("--secondary-method"))
        options.secondaryMethod = ParseMethod("--secondary-method", *m);
    FramePlan plan = FramePlanFrom(args);
    lang::Options langOptions = LangOptionsFrom(args, options.width, options.height);
    SetFrame(langOptions, plan, plan.firstFrame);
    auto scene = LoadScene(c.scene, langOptions);
    if (!scene) {
        *note = "scene has errors";
        return false;
    }
    try {
        render::Image frame = render::Render(*scene, options);
        *rgb = image::EncodeSrgb8(ColourView(frame));
        *w = frame.width;
        *h = frame.height;
    } catch (const render::RenderError& e) {
        *note = e.message;
        return false;
    }
    return true;
}

}  // namespace

int RunTest(const Words& words) {
    GoldenThresholds th;
    std::string dir, goldenDir, outDir = "out/test";
    bool update = false;
    int threads = 0;
    std::vector<GoldenCase> cases;
    try {
        Arguments args(
            words,
            {"--golden", "--fail", "--failpercent", "--hardfail", "--warn", "--out", "--threads"},
            {"--update", "--help"}, {{"-h", "--help"}});
        if (args.Has("--help")) {
            std::printf(
                "usage: nsc test DIR --golden GDIR [--update] [--fail F] "
                "[--failpercent P] [--hardfail H] [--out DIR] [--threads N]\n");
            return kExitOk;
        }
        if (args.Positionals().size() != 1) throw UsageError{"give exactly one folder of scenes"};
        dir = args.Positionals()[0];
        auto g = args.Value("--golden");
        if (!g) throw UsageError{"no folder of golden images given (--golden GDIR)"};
        goldenDir = *g;
        th.fail = args.Double("--fail").value_or(th.fail);
        th.failPercent = args.Double("--failpercent").value_or(th.failPercent);
        th.hardFail = args.Double("--hardfail").value_or(th.hardFail);
        th.warn = args.Double("--warn").value_or(std::min(th.warn, th.fail));
        outDir = args.Value("--out").value_or(outDir);
        threads = args.Int("--threads", 1, 1024).value_or(0);
        update = args.Has("--update");
        cases = ReadGoldenCases(dir);
        if (cases.empty()) throw UsageError{"no scenes in '" + dir + "'"};
    } catch (const UsageError& e) {
        return UsageFailure("test", e.message);
    }

    const image::OiioModule* oiio = nullptr;
    if (!update) {
        oiio = &image::LoadOiioModule();
        if (!oiio->Loaded()) {
            std::fprintf(stderr, "nsc: error: %s\n", oiio->error.c_str());
            return kExitInternal;
        }
    }
    // Goldens, renders and difference images may not replace a scene (a link in GDIR or --out).
    for (const GoldenCase& c : cases) image::ProtectInput(c.scene, "a scene of the test");
    std::error_code ec;
    if (update) fs::create_directories(goldenDir, ec);

    std::printf("%-24s %9s %10s %12s  %s\n", "scene", "PSNR", "max error", "over fail", "verdict");
    int failures = 0;
    std::vector<std::string> written;
    for (const GoldenCase& c : cases) {
        CaseOutcome o;
        std::vector<unsigned char> rgb;
        int w = 0, h = 0;
        bool rendered = false;
        try {
            rendered = RenderCase(c, threads, &rgb, &w, &h, &o.note);
        } catch (const UsageError& e) {
            o.note = "bad options in the manifest: " + e.message;
        }
        const std::string golden = (fs::path(goldenDir) / (c.name + ".png")).string();
        if (!rendered) {
            o.verdict = Verdict::Error;
        } else if (update) {
            image::AtomicOutput out(golden);
            auto s = out.CheckWritable();
            if (s.ok) s = image::WritePng8(out.TempPath(), w, h, rgb.data());
            if (s.ok) s = out.Commit();
            o.verdict = s.ok ? Verdict::Updated : Verdict::Error;
            o.note = s.ok ? golden : s.message;
        } else if (!fs::exists(golden, ec)) {
            o.verdict = Verdict::Fail;
            o.note = "no golden image " + golden + " (run with --update to create it)";
        } else {
            fs::create_directories(outDir, ec);
            const std::string diffPath = (fs::path(outDir) / (c.name + ".diff.png")).string();
            char err[1024] = {0};
            if (oiio->compare(rgb.data(), w, h, golden.c_str(), th.fail, th.warn, diffPath.c_str(),
                              16.0, &o.cmp, err, sizeof err) != 0) {
                o.verdict = Verdict::Error;
                o.note = err;
            } else {
                const double over = o.cmp.pixels ? 100.0 * o.cmp.pixelsOverFail / o.cmp.pixels : 0;
                const bool fail =
                    o.cmp.sizeMismatch || over > th.failPercent || o.cmp.maxError > th.hardFail;
                o.verdict = fail                       ? Verdict::Fail
                            : o.cmp.pixelsOverWarn > 0 ? Verdict::Warn
                                                       : Verdict::Pass;
                if (o.cmp.sizeMismatch)
                    o.note = "size " + std::to_string(w) + "x" + std::to_string(h) + ", golden " +
                             std::to_string(o.cmp.referenceWidth) + "x" +
                             std::to_string(o.cmp.referenceHeight);
                if (fail) {
                    const std::string renderPath = (fs::path(outDir) / (c.name + ".png")).string();
                    image::AtomicOutput out(renderPath);
                    auto s = image::WritePng8(out.TempPath(), w, h, rgb.data());
                    if (s.ok) s = out.Commit();
                    written.push_back(renderPath);
                    written.push_back(diffPath);
                } else {
                    fs::remove(diffPath, ec);
                }
            }
        }
        if (o.verdict == Verdict::Fail || o.verdict == Verdict::Error) ++failures;
        char psnr[32] = "-", maxErr[32] = "-", over[32] = "-";
        if (rendered && !update && o.cmp.pixels) {
            if (std::isinf(o.cmp.psnr))
                std::snprintf(psnr, sizeof psnr, "inf");
            else
                std::snprintf(psnr, sizeof psnr, "%.2f", o.cmp.psnr);
            std::snprintf(maxErr, sizeof maxErr, "%.4f", o.cmp.maxError);
            std::snprintf(over, sizeof over, "%lld (%.3f%%)", o.cmp.pixelsOverFail,
                          100.0 * o.cmp.pixelsOverFail / o.cmp.pixels);
        }
        std::printf("%-24s %9s %10s %12s  %s%s%s\n", c.name.c_str(), psnr, maxErr, over,
                    VerdictName(o.verdict), o.note.empty() ? "" : "  ", o.note.c_str());
        std::fflush(stdout);
    }
    if (!written.empty()) {
        std::printf("\nfailing renders and difference images (x16):\n");
        for (const std::string& p : written) std::printf("  %s\n", p.c_str());
        std::printf(
            "if the new renders are right, update the goldens: nsc test %s --golden %s "
            "--update\n",
            dir.c_str(), goldenDir.c_str());
    }
    std::printf("\n%zu passed, %d failed\n", cases.size() - failures, failures);
    return failures ? kExitTestFailed : kExitOk;
}

}  // namespace nsc::cli
