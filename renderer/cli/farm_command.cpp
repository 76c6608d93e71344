// nsc farm: a render split into frame-tiles, run as a Slurm job array (or locally), then merged.
//
// Design note. The work folder beside the output holds everything a task needs: job.json (the
// scene, the render's words with absolute paths, the frame-tiles), task.sh and merge.sh (what
// sbatch runs) and the parts with their sidecars. A task renders its K frame-tiles in one
// process (`nsc farm --run DIR --task J`), so what a process sets up once (the OpenGL context
// of the seed map) is paid once per task; a part whose sidecar exists is done, which is how
// --resume and the tasks themselves skip finished work. The merge job (afterok on the array)
// assembles each frame with nsc merge's code. A shared filesystem is assumed: the nodes read
// the scene and write the parts at the paths recorded here.
#include <cstdio>
#include <filesystem>
#include <set>
#include <thread>

#include "renderer/cli/arguments.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/farm_job.h"
#include "renderer/cli/farm_slurm.h"
#include "renderer/cli/scene_options.h"
#include "renderer/farm/merge.h"
#include "renderer/farm/tile_split.h"

namespace nsc::cli {
namespace {

namespace fs = std::filesystem;
using farm::Json;
using namespace farmjob;

int RunTask(const std::string& work, const FarmJob& job, int task) {
    if (task < 1 || task > job.Tasks()) {
        std::fprintf(stderr, "nsc: error: task %d of a job of %d tasks\n", task, job.Tasks());
        return kExitUsage;
    }
    std::error_code ec;
    fs::create_directories(work + "/parts", ec);
    const size_t begin = static_cast<size_t>(task - 1) * job.chunk;
    const size_t end = std::min(job.units.size(), begin + job.chunk);
    for (size_t i = begin; i < end; ++i) {
        const Unit& u = job.units[i];
        if (UnitDone(work, job, u)) continue;
        Words words = job.render;
        const std::string base = work + "/parts/t" + std::to_string(u.tile) + "_.exr";
        words.insert(words.end(),
                     {"-o", base, "--tile",
                      std::to_string(u.tile) + "/" + std::to_string(job.tiles), "--quiet"});
        if (job.animated) words.insert(words.end(), {"--frame", std::to_string(u.frame)});
        if (!job.aov.empty())
            words.insert(words.end(),
                         {"--aov", work + "/parts/t" + std::to_string(u.tile) + "_.aov.exr"});
        std::fprintf(stderr, "nsc: farm: task %d: frame %d, tile %d/%d\n", task, u.frame, u.tile,
                     job.tiles);
        if (int code = RunRender(words); code != kExitOk) return code;
    }
    return kExitOk;
}

int RunMergeJob(const std::string& work, const FarmJob& job) {
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (int frame = job.firstFrame; frame <= job.lastFrame; ++frame) {
        farm::MergeRequest request;
        for (const Unit& u : job.units)
            if (u.frame == frame) request.parts.push_back(PartImage(work, job, u, false));
        request.output = FrameOutput(job, job.output, frame);
        // The AOV parts are found through the colour parts' sidecars.
        if (!job.aov.empty()) request.aov = FrameOutput(job, job.aov, frame);
        request.threads = cores;
        const farm::MergeOutcome o = farm::MergeParts(request);
        if (o.status != farm::MergeOutcome::Status::Ok) {
            std::fprintf(stderr, "nsc: error: frame %d: %s\n", frame, o.message.c_str());
            return o.status == farm::MergeOutcome::Status::Io ? kExitIo : kExitSceneError;
        }
        std::fprintf(stderr, "nsc: wrote %s\n", request.output.c_str());
    }
    return kExitOk;
}
int RunLocal(const std::string& work, const FarmJob& job, const std::vector<int>& tasks) {
    for (int t : tasks) {
        const std::string command = "bash " + Quote(work + "/task.sh") + " " + std::to_string(t) +
                                    " >" + Quote(LogOf(work, t)) + " 2>&1";
        std::fprintf(stderr, "nsc: farm: task %d of %d\n", t, job.Tasks());
        if (std::system(command.c_str()) != 0) {
            std::fprintf(stderr, "nsc: farm: task %d failed (see %s)\n", t, LogOf(work, t).c_str());
        }
    }
    if (!MissingTasks(work, job).empty()) return ReportFailures(work, job, tasks);
    const std::string merge =
        "bash " + Quote(work + "/merge.sh") + " >" + Quote(work + "/logs/merge.log") + " 2>&1";
    if (std::system(merge.c_str()) != 0) {
        std::fprintf(stderr, "nsc: error: the merge failed (see %s/logs/merge.log)\n",
                     work.c_str());
        return kExitTestFailed;
    }
    std::fprintf(stderr, "nsc: farm: done: %s\n", job.output.c_str());
    return kExitOk;
}
// The render words every part shares: the user's, paths made absolute.
Words RenderWords(const Words& words, const std::string& scene) {
    static const std::set<std::string> farmValued = {"--output", "-o",       "--tiles", "--chunk",
                                                     "--engine", "--sbatch", "--aov"};
    static const std::set<std::string> farmFlags = {"--wait", "--resume", "--quiet"};
    static const std::set<std::string> pathValued = {"--include-path", "-I", "--allow-read",
                                                     "--allow-write"};
    Words out = {Absolute(scene)};
    for (size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if (farmFlags.count(w)) continue;
        if (farmValued.count(w)) {
            ++i;
            continue;
        }
        if (w == scene) continue;
        out.push_back(w);
        if (pathValued.count(w) && i + 1 < words.size()) out.push_back(Absolute(words[++i]));
    }
    return out;
}

std::string ScriptOf(const FarmJob& job, const std::string& work, const std::string& what) {
    return "#!/bin/bash\n# nsc farm: " + what + " of " + job.scene + " -> " + job.output +
           "\n# A shared filesystem is assumed: every node reads and writes these paths.\n" +
           "cd " + Quote(job.cwd) + " || exit 1\n" + "exec " + Quote(job.nsc) + " farm --run " +
           Quote(work) +
           (what == "merge" ? std::string(" --merge\n")
                            : std::string(" --task \"${1:-$SLURM_ARRAY_TASK_ID}\"\n"));
}

}  // namespace

int RunFarm(const Words& words) {
    std::vector<std::string> valued = SceneValuedOptions();
    valued.insert(valued.end(),
                  {"--output", "--tiles", "--chunk", "--engine", "--sbatch", "--aov", "--threads",
                   "--spp", "--nurbs-method", "--secondary-method", "--run", "--task"});
    std::vector<std::string> flags = SceneFlagOptions();
    flags.insert(flags.end(), {"--wait", "--resume", "--merge", "--quiet", "--help"});
    std::string work, engine, sbatchArgs;
    FarmJob job;
    bool wait = false, resume = false;
    try {
        Arguments args(words, valued, flags, SceneAliases());
        if (args.Has("--help")) {
            for (const Command& c : AllCommands())
                if (std::string(c.name) == "farm") std::printf("usage: nsc %s\n", c.usage);
            return kExitOk;
        }
        if (auto run = args.Value("--run")) {
            // Inside a task or the merge job.
            std::string error;
            const std::optional<FarmJob> recorded = ReadJob(*run, &error);
            if (!recorded) {
                std::fprintf(stderr, "nsc: error: %s\n", error.c_str());
                return kExitIo;
            }
            if (args.Has("--merge")) return RunMergeJob(*run, *recorded);
            return RunTask(*run, *recorded, args.Int("--task", 1, 1 << 30).value_or(0));
        }
        if (args.Positionals().size() != 1)
            throw UsageError{args.Positionals().empty() ? "no scene file given"
                                                        : "more than one scene file given"};
        const std::string scene = args.Positionals()[0];
        if (scene == "-") throw UsageError{"nsc farm needs a scene file, not standard input"};
        const auto out = args.Value("--output");
        if (!out || out->empty()) throw UsageError{"no output file given (-o FILE)"};
        engine = args.Value("--engine").value_or("");
        if (engine != "slurm" && engine != "local")
            throw UsageError{"option --engine needs slurm or local" +
                             (engine.empty() ? std::string() : ", not '" + engine + "'")};
        sbatchArgs = args.Value("--sbatch").value_or("");
        wait = args.Has("--wait");
        resume = args.Has("--resume");
        job.scene = Absolute(scene);
        job.output = Absolute(*out);
        if (auto aov = args.Value("--aov")) job.aov = Absolute(*aov);
        job.cwd = fs::current_path().string();
        job.nsc = fs::read_symlink("/proc/self/exe").string();
        job.tiles = args.Int("--tiles", 1, 4096).value_or(1);
        job.chunk = args.Int("--chunk", 1, 1 << 20).value_or(1);
        const FramePlan frames = FramePlanFrom(args);
        job.animated = frames.animated;
        job.numbered = frames.numbered;
        job.firstFrame = frames.firstFrame;
        job.lastFrame = frames.lastFrame;
        job.finalFrame = frames.finalFrame;
        const int width = args.Int("--width", 1, 16384).value_or(800);
        const int height = args.Int("--height", 1, 16384).value_or(600);
        if (!farm::GridOf(width, height, job.tiles))
            throw UsageError{"a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image has no split into " + std::to_string(job.tiles) + " tiles"};
        job.render = RenderWords(words, scene);
        for (int f = job.firstFrame; f <= job.lastFrame; ++f)
            for (int t = 1; t <= job.tiles; ++t) job.units.push_back({f, t});
        work = WorkFolderOf(job.output);
    } catch (const UsageError& e) {
        return UsageFailure("farm", e.message);
    }
    std::error_code ec;
    if (resume) {
        std::string error;
        const std::optional<FarmJob> recorded = ReadJob(work, &error);
        if (!recorded) {
            std::fprintf(stderr, "nsc: error: --resume: %s\n", error.c_str());
            return kExitIo;
        }
        if (ToJson(*recorded).Find("render")->Dump() != ToJson(job).Find("render")->Dump() ||
            recorded->tiles != job.tiles || recorded->units.size() != job.units.size()) {
            std::fprintf(stderr,
                         "nsc: error: --resume: %s/job.json was written for other options; "
                         "resume with the same command line, or remove the folder\n",
                         work.c_str());
            return kExitUsage;
        }
        job.chunk = recorded->chunk;  // the task numbering is the recorded one
    } else {
        fs::remove_all(work + "/parts", ec);
    }
    fs::create_directories(work + "/parts", ec);
    fs::create_directories(work + "/logs", ec);
    for (const auto& [path, text] : {std::pair{work + "/job.json", ToJson(job).Dump() + "\n"},
                                     std::pair{work + "/task.sh", ScriptOf(job, work, "task")},
                                     std::pair{work + "/merge.sh", ScriptOf(job, work, "merge")}})
        if (image::IoStatus s = WriteText(path, text); !s.ok) {
            std::fprintf(stderr, "nsc: error: %s\n", s.message.c_str());
            return kExitIo;
        }
    const std::vector<int> tasks = MissingTasks(work, job);
    std::fprintf(stderr, "nsc: farm: %zu frame-tiles in %d tasks (%zu to run), work folder %s\n",
                 job.units.size(), job.Tasks(), tasks.size(), work.c_str());
    if (engine == "local") return RunLocal(work, job, tasks);
    return SubmitSlurm(work, job, tasks, sbatchArgs, wait);
}

}  // namespace nsc::cli
