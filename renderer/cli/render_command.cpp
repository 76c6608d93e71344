// nsc render: scene file in, image file out.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <thread>

#include "renderer/cli/antialias_options.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/farm_part.h"
#include "renderer/cli/frame_output.h"
#include "renderer/cli/povray_options.h"
#include "renderer/cli/progress.h"
#include "renderer/cli/scene_options.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/image_io.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct RenderRequest {
    std::string scene, output, stats, aov;
    render::Options options;
    FramePlan frames;
    bool quiet = false;
    std::optional<PartPlan> part;  ///< --region, --tile
};

// The files one frame writes; as POV-Ray, an animation (--frames) numbers every one.
struct FrameFiles {
    std::string output, aov, stats;
};

FrameFiles FilesOf(const RenderRequest& req, int frame) {
    auto numbered = [&](const std::string& path) {
        return path.empty() || !req.frames.numbered ? path
                                                    : FramePath(path, frame, req.frames.finalFrame);
    };
    return {numbered(req.output), numbered(req.aov), numbered(req.stats)};
}

// Fails on an unwritable output before the render is spent on it (the JSON of --stats needs
// no known extension; images do).
int CheckFrameFiles(const FrameFiles& files) {
    image::IoStatus s = image::CheckOutputPath(files.output);
    if (s.ok && !files.aov.empty()) s = image::CheckOutputPath(files.aov);
    if (s.ok && !files.stats.empty()) s = image::CheckWritable(files.stats);
    if (s.ok) return kExitOk;
    std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
    return kExitIo;
}

// Two options naming one file would have the second write replace the first's.
void RejectSharedFiles(const RenderRequest& req) {
    const std::pair<const char*, const std::string*> named[] = {
        {"-o", &req.output}, {"--aov", &req.aov}, {"--stats", &req.stats}};
    auto where = [](const std::string& path) {
        std::error_code ec;
        const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
        std::filesystem::path resolved = std::filesystem::weakly_canonical(absolute, ec);
        return ec ? absolute.lexically_normal() : resolved;
    };
    auto same = [&where](const std::string& a, const std::string& b) {
        std::error_code ec;
        return std::filesystem::equivalent(a, b, ec) || where(a) == where(b);
    };
    for (size_t i = 0; i < std::size(named); ++i)
        for (size_t k = i + 1; k < std::size(named); ++k)
            if (!named[i].second->empty() && !named[k].second->empty() &&
                same(*named[i].second, *named[k].second))
                throw UsageError{std::string("options ") + named[i].first + " and " +
                                 named[k].first + " name the same file '" + *named[k].second + "'"};
}

int RenderFrame(const RenderRequest& req, lang::Options langOptions, int frame) {
    const auto start = Clock::now();
    const FrameFiles files = FilesOf(req, frame);
    const std::string& output = files.output;
    const std::string& aov = files.aov;
    const std::string& statsPath = files.stats;
    // Checked again: files can change while earlier frames render.
    if (int code = CheckFrameFiles(files); code != kExitOk) return code;
    SetFrame(langOptions, req.frames, frame);
    lang::Result evaluated;
    std::optional<scene::Description> scene = LoadScene(req.scene, langOptions, &evaluated);
    if (!scene) {
        if (evaluated.errors == 0) return kExitIo;  // could not even read the file
        return kExitSceneError;
    }
    // Nor may an output replace a file the scene included.
    for (const std::string& read : evaluated.filesRead)
        image::ProtectInput(read, "a file the scene read");
    for (const std::shared_ptr<scene::ImageFile>& read : scene->images)
        image::ProtectInput(read->path, "an image the scene reads");
    if (int code = CheckFrameFiles(files); code != kExitOk) return code;
    RunTimings timings;
    timings.parse = evaluated.parseSeconds;
    timings.evaluate = evaluated.evaluateSeconds;

    render::Options options = req.options;
    options.wantAovs = !aov.empty();
    if (req.part) {
        const farm::Region& r = req.part->region;
        options.region = render::ImageRegion{r.x0, r.y0, r.x1, r.y1};
    }
    options.maxMemoryBytes = langOptions.limits.maxMemoryBytes;
    Progress progress(Progress::WantedOnStderr(req.quiet), "rendering");
    options.progress = [&progress](double f) { progress.Update(f); };
    render::Stats stats;
    render::Image frameImage;
    try {
        frameImage = render::Render(*scene, options, &stats);
    } catch (const render::RenderError& e) {
        progress.Finish();
        return ReportRenderError(e);
    }
    progress.Finish();
    for (const std::string& w : stats.warnings)
        std::fprintf(stderr, "nsc: warning: %s\n", w.c_str());
    timings.build = stats.buildSeconds;
    timings.render = stats.renderSeconds;

    // The image's encoding uses the render's threads (the file is the same for any number).
    const int threads = options.threads > 0
                            ? options.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const auto writeStart = Clock::now();
    // A part's EXR files say where it lies (the data window); the sidecar says it for any format.
    auto placed = [&](image::ImageView view) {
        if (req.part) {
            view.originX = req.part->region.x0;
            view.originY = req.part->region.y0;
            view.fullWidth = options.width;
            view.fullHeight = options.height;
        }
        return view;
    };
    if (auto s = image::WriteImage(output, placed(ColourView(frameImage)), threads); !s.ok) {
        std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
        return kExitIo;
    }
    if (!aov.empty()) {
        if (auto s = image::WriteImage(aov, placed(AovView(frameImage))); !s.ok) {
            std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
            return kExitIo;
        }
    }
    if (req.part) {
        const farm::Json partOptions =
            PartOptions(*req.part, options, !aov.empty(), req.frames.animated, frame,
                        req.frames.ClockOf(frame));
        if (auto s = WritePartSidecar(*req.part, req.scene, evaluated.filesRead, output, aov,
                                      options.width, options.height, partOptions);
            !s.ok) {
            std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
            return kExitIo;
        }
    }
    timings.write = Since(writeStart);
    timings.total = Since(start);
    if (!req.stats.empty()) {
        if (auto s = WriteStatsJson(statsPath, req.scene, options, threads, stats, timings);
            !s.ok) {
            std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
            return kExitIo;
        }
    }
    if (!req.quiet) std::fprintf(stderr, "nsc: wrote %s\n", output.c_str());
    return kExitOk;
}

// nsc render's options, for Arguments and for the POV-Ray translator.
CommandOptions RenderOptions() {
    CommandOptions o{
        "render", SceneValuedOptions(), {"--quiet", "--help", "--strict"}, SceneAliases()};
    o.valued.insert(o.valued.end(), {"--output", "--threads", "--spp", "--stats", "--aov",
                                     "--nurbs-method", "--secondary-method"});
    for (std::string& name : AntialiasOptionNames()) o.valued.push_back(std::move(name));
    for (const std::string& part : PartValuedOptions()) o.valued.push_back(part);
    return o;
}

// The request the options make (throws UsageError).
void ReadRequest(const Arguments& args, RenderRequest& req, lang::Options& langOptions) {
    if (args.Positionals().size() != 1)
        throw UsageError{args.Positionals().empty() ? "no scene file given"
                                                    : "more than one scene file given"};
    req.scene = args.Positionals()[0];
    auto out = args.Value("--output");
    if (!out || out->empty()) throw UsageError{"no output file given (-o FILE)"};
    req.output = *out;
    req.options.width = args.Int("--width", 1, 16384).value_or(800);
    req.options.height = args.Int("--height", 1, 16384).value_or(600);
    req.options.threads = args.Int("--threads", 1, 1024).value_or(0);
    req.options.samplesPerPixel = args.Int("--spp", 1, 4096).value_or(1);
    req.options.antialias = ReadAntialias(args);
    if (auto m = args.Value("--nurbs-method"))
        req.options.cameraMethod = ParseMethod("--nurbs-method", *m);
    if (auto m = args.Value("--secondary-method"))
        req.options.secondaryMethod = ParseMethod("--secondary-method", *m);
    req.stats = args.Value("--stats").value_or("");
    req.aov = args.Value("--aov").value_or("");
    const image::BuiltinFormat* aovFormat = image::BuiltinFormatOf(req.aov);
    if (!req.aov.empty() && !(aovFormat && aovFormat->allChannels))
        throw UsageError{"option --aov needs a .exr file, not '" + req.aov + "'"};
    req.quiet = args.Has("--quiet");
    req.frames = FramePlanFrom(args);
    langOptions = LangOptionsFrom(args, req.options.width, req.options.height);
    // A scene may write its data files (#fopen) beside the image too, as POV-Ray lets it.
    langOptions.writeFolders.push_back(
        std::filesystem::path(req.output).parent_path().empty()
            ? std::string(".")
            : std::filesystem::path(req.output).parent_path().string());
    RejectSharedFiles(req);
}

// nsc render's words, or POV-Ray's command line (`nsc +Iscene.pov ...`), which is rendered the
// same way once translated; usage errors show that command line's usage.
int RenderWith(const Words& given, CommandLine line) {
    const std::string usage = line == CommandLine::kPovray ? "povray" : "render";
    RenderRequest req;
    lang::Options langOptions;
    try {
        const CommandOptions command = RenderOptions();
        const Words words = TranslatedWords(given, command, line);
        Arguments args(words, command.valued, command.flags, command.aliases);
        if (args.Has("--help")) {
            for (const Command& c : AllCommands())
                if (std::string(c.name) == "render") std::printf("usage: nsc %s\n", c.usage);
            return kExitOk;
        }
        ReadRequest(args, req, langOptions);
        req.part = PartPlanFrom(args, words, req.scene, req.options.width, req.options.height);
    } catch (const UsageError& e) {
        return UsageFailure(usage, e.message);
    } catch (const IniReadError& e) {
        std::fprintf(stderr, "nsc: error: %s\n", e.message.c_str());
        return kExitIo;
    }
    image::InstallInterruptCleanup();
    image::ProtectInput(req.scene, "the scene file");
    for (int frame = req.frames.firstFrame; frame <= req.frames.lastFrame; ++frame)
        if (int code = CheckFrameFiles(FilesOf(req, frame)); code != kExitOk) return code;
    for (int frame = req.frames.firstFrame; frame <= req.frames.lastFrame; ++frame)
        if (int code = RenderFrame(req, langOptions, frame); code != kExitOk) return code;
    return kExitOk;
}

}  // namespace

int RunRender(const Words& words) {
    return RenderWith(words, CommandLine::kNsc);
}

int RunPovray(const Words& words) {
    return RenderWith(words, CommandLine::kPovray);
}

}  // namespace nsc::cli
