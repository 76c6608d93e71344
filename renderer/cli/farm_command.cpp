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
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "renderer/cli/arguments.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/frame_output.h"
#include "renderer/cli/scene_options.h"
#include "renderer/farm/json.h"
#include "renderer/farm/merge.h"
#include "renderer/farm/part.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli {
namespace {

namespace fs = std::filesystem;
using farm::Json;

struct Unit {
    int frame = 1, tile = 1;
};

// What job.json records.
struct FarmJob {
    std::string scene, output, aov, cwd, nsc;
    Words render;  ///< nsc render's words for every part (absolute paths), without -o/--tile
    bool animated = false, numbered = false;
    int firstFrame = 1, lastFrame = 1, finalFrame = 1;
    int tiles = 1, chunk = 1;
    std::vector<Unit> units;
    int Tasks() const { return (static_cast<int>(units.size()) + chunk - 1) / chunk; }
};

std::string Absolute(const std::string& path) {
    std::error_code ec;
    const fs::path a = fs::absolute(path, ec);
    return (ec ? fs::path(path) : a).lexically_normal().string();
}

std::string Quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string WorkFolderOf(const std::string& output) {
    const fs::path o(Absolute(output));
    return (o.parent_path() / (o.stem().string() + ".farm")).string();
}

// The part image of a unit (what nsc render names it: numbered in an animation).
std::string PartImage(const std::string& work, const FarmJob& job, const Unit& u, bool aov) {
    const std::string base =
        work + "/parts/t" + std::to_string(u.tile) + (aov ? "_.aov.exr" : "_.exr");
    return job.numbered ? FramePath(base, u.frame, job.finalFrame) : base;
}

std::string FrameOutput(const FarmJob& job, const std::string& path, int frame) {
    return job.numbered ? FramePath(path, frame, job.finalFrame) : path;
}

bool UnitDone(const std::string& work, const FarmJob& job, const Unit& u) {
    const std::string image = PartImage(work, job, u, false);
    return fs::exists(farm::SidecarPathOf(image)) && fs::exists(image) &&
           (job.aov.empty() || fs::exists(PartImage(work, job, u, true)));
}

Json ToJson(const FarmJob& job) {
    Json render = Json::Array();
    for (const std::string& w : job.render) render.Push(Json::String(w));
    Json units = Json::Array();
    for (const Unit& u : job.units)
        units.Push(Json::Array({Json::Number(u.frame), Json::Number(u.tile)}));
    Json j = Json::Object();
    j.Set("nsc_farm", Json::Number(1));
    j.Set("scene", Json::String(job.scene)).Set("output", Json::String(job.output));
    j.Set("aov", Json::String(job.aov)).Set("cwd", Json::String(job.cwd));
    j.Set("nsc", Json::String(job.nsc)).Set("render", std::move(render));
    j.Set("animated", Json::Bool(job.animated)).Set("numbered", Json::Bool(job.numbered));
    j.Set("frames", Json::Array({Json::Number(job.firstFrame), Json::Number(job.lastFrame),
                                 Json::Number(job.finalFrame)}));
    j.Set("tiles", Json::Number(job.tiles)).Set("chunk", Json::Number(job.chunk));
    j.Set("units", std::move(units));
    return j;
}

std::optional<FarmJob> ReadJob(const std::string& work, std::string* error) {
    std::ifstream in(work + "/job.json");
    if (!in) {
        *error = "no farm job in '" + work + "' (job.json is missing)";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    const std::optional<Json> j = farm::ParseJson(text.str(), error);
    auto str = [&](const char* k) {
        const Json* v = j ? j->Find(k) : nullptr;
        return v && v->kind() == Json::Kind::String ? v->AsString() : std::string();
    };
    auto num = [&](const Json* v) {
        return v && v->kind() == Json::Kind::Number ? static_cast<int>(v->AsNumber()) : 0;
    };
    if (!j || !j->Find("units") || !j->Find("render") || !j->Find("frames")) {
        *error = work + "/job.json: not a farm job" + (error->empty() ? "" : ": " + *error);
        return std::nullopt;
    }
    FarmJob job;
    job.scene = str("scene");
    job.output = str("output");
    job.aov = str("aov");
    job.cwd = str("cwd");
    job.nsc = str("nsc");
    for (const Json& w : j->Find("render")->Items()) job.render.push_back(w.AsString());
    job.animated = j->Find("animated") && j->Find("animated")->AsBool();
    job.numbered = j->Find("numbered") && j->Find("numbered")->AsBool();
    const auto& frames = j->Find("frames")->Items();
    if (frames.size() == 3) {
        job.firstFrame = num(&frames[0]);
        job.lastFrame = num(&frames[1]);
        job.finalFrame = num(&frames[2]);
    }
    job.tiles = std::max(1, num(j->Find("tiles")));
    job.chunk = std::max(1, num(j->Find("chunk")));
    for (const Json& u : j->Find("units")->Items())
        if (u.Items().size() == 2) job.units.push_back({num(&u.Items()[0]), num(&u.Items()[1])});
    return job;
}

image::IoStatus WriteText(const std::string& path, const std::string& text) {
    image::TextOutput out(path);
    out << text;
    return out.Commit();
}

// Runs a command line through the shell; its standard output, and *status the exit status.
std::string Capture(const std::string& command, int* status) {
    std::string out;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) {
        *status = -1;
        return out;
    }
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
    const int raw = pclose(pipe);
    *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
    return out;
}

// Slurm's client commands must be on the PATH for --engine slurm.
bool HaveSbatch() {
    int status = 0;
    Capture("command -v sbatch >/dev/null 2>&1", &status);
    return status == 0;
}

std::string Trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
    return s;
}

// --- inside a task or the merge job -------------------------------------------------------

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
        if (!job.aov.empty()) {
            request.aov = FrameOutput(job, job.aov, frame);
            // The AOV parts are named in the colour parts' sidecars.
        }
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

// --- submitting ---------------------------------------------------------------------------

struct Submission {
    std::vector<int> tasks;  ///< array indices submitted
    std::string arrayJob, mergeJob;
};

std::string TaskList(const std::vector<int>& tasks) {
    std::string s;
    for (int t : tasks) {
        if (!s.empty()) s += ',';
        s += std::to_string(t);
    }
    return s;
}

std::vector<int> MissingTasks(const std::string& work, const FarmJob& job) {
    std::vector<int> missing;
    for (int t = 1; t <= job.Tasks(); ++t) {
        const size_t begin = static_cast<size_t>(t - 1) * job.chunk;
        const size_t end = std::min(job.units.size(), begin + job.chunk);
        for (size_t i = begin; i < end; ++i)
            if (!UnitDone(work, job, job.units[i])) {
                missing.push_back(t);
                break;
            }
    }
    return missing;
}

int PartsDone(const std::string& work, const FarmJob& job) {
    int done = 0;
    for (const Unit& u : job.units) done += UnitDone(work, job, u);
    return done;
}

std::string LogOf(const std::string& work, int task) {
    return work + "/logs/task-" + std::to_string(task) + ".log";
}

// Failed tasks: those the array ran whose parts are still missing, with their logs.
int ReportFailures(const std::string& work, const FarmJob& job, const std::vector<int>& ran) {
    const std::vector<int> missing = MissingTasks(work, job);
    std::set<int> ranSet(ran.begin(), ran.end());
    std::string names;
    for (int t : missing)
        if (ranSet.count(t)) names += "\n  task " + std::to_string(t) + ": " + LogOf(work, t);
    std::fprintf(stderr,
                 "nsc: error: %zu of %d tasks failed (their parts are missing); rerun with "
                 "--resume after fixing the cause:%s\n",
                 missing.size(), job.Tasks(), names.c_str());
    return kExitTestFailed;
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

// The job's state from scontrol (squeue forgets it when it ends; sacct needs slurmdbd).
std::string JobState(const std::string& id) {
    int status = 0;
    const std::string out = Capture("scontrol show job " + id + " 2>/dev/null", &status);
    const size_t at = out.find("JobState=");
    if (status != 0 || at == std::string::npos) return "";
    return out.substr(at + 9, out.find_first_of(" \n", at) - at - 9);
}

int WaitForSlurm(const std::string& work, const FarmJob& job, const Submission& s) {
    constexpr int kSqueueRetries = 120;  // a minute of half-second polls
    int squeueFailures = 0;
    std::string last;
    for (;;) {
        int status = 0;
        const std::string ids = s.arrayJob.empty() ? s.mergeJob : s.arrayJob + "," + s.mergeJob;
        std::string queue = Capture("squeue -h -r -j " + ids + " -o '%i %t' 2>&1", &status);
        // Jobs purged from the controller's memory are unknown ids: no longer queued. Any other
        // failure (the controller restarting) is waited out for a while.
        if (status != 0 && queue.find("Invalid job id") != std::string::npos) {
            queue.clear();
        } else if (status != 0) {
            if (++squeueFailures > kSqueueRetries) {
                std::fprintf(stderr, "nsc: error: squeue keeps failing: %s\n",
                             Trimmed(queue).c_str());
                return kExitIo;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            continue;
        }
        squeueFailures = 0;
        int running = 0, pending = 0;
        bool mergeQueued = false, arrayQueued = false;
        std::istringstream lines(queue);
        for (std::string id, state; lines >> id >> state;) {
            const bool isMerge = id == s.mergeJob;
            (isMerge ? mergeQueued : arrayQueued) = true;
            if (!isMerge) (state == "R" ? running : pending) += 1;
        }
        const std::string line =
            std::to_string(PartsDone(work, job)) + "/" + std::to_string(job.units.size()) +
            " parts, " + std::to_string(running) + " tasks running, " + std::to_string(pending) +
            " pending" + (mergeQueued && !arrayQueued ? ", merging" : "");
        if (line != last) std::fprintf(stderr, "nsc: farm: %s\n", line.c_str());
        last = line;
        if (!arrayQueued && !MissingTasks(work, job).empty()) {
            // afterok can no longer hold: the merge job would wait forever.
            int ignored = 0;
            Capture("scancel " + s.mergeJob + " 2>/dev/null", &ignored);
            return ReportFailures(work, job, s.tasks);
        }
        if (!arrayQueued && !mergeQueued) {
            const std::string state = JobState(s.mergeJob);
            if (state != "COMPLETED") {
                std::fprintf(stderr,
                             "nsc: error: the merge job %s ended %s (see %s/logs/merge.log)\n",
                             s.mergeJob.c_str(),
                             state.empty() ? "in an unknown state" : state.c_str(), work.c_str());
                return kExitTestFailed;
            }
            std::fprintf(stderr, "nsc: farm: done: %s\n", job.output.c_str());
            return kExitOk;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
}

int SubmitSlurm(const std::string& work, const FarmJob& job, const std::vector<int>& tasks,
                const std::string& sbatchArgs, bool wait) {
    if (!HaveSbatch()) {
        std::fprintf(stderr,
                     "nsc: error: --engine slurm needs Slurm's sbatch, squeue and scontrol "
                     "on the PATH (or use --engine local)\n");
        return kExitIo;
    }
    Submission s;
    s.tasks = tasks;
    int status = 0;
    const std::string name = "nsc-" + fs::path(job.output).stem().string();
    if (!tasks.empty()) {
        const std::string command = "sbatch --parsable --job-name=" + Quote(name) +
                                    " --array=" + TaskList(tasks) +
                                    " --output=" + Quote(work + "/logs/task-%a.log") + " " +
                                    sbatchArgs + " " + Quote(work + "/task.sh");
        s.arrayJob = Trimmed(Capture(command, &status));
        s.arrayJob = s.arrayJob.substr(0, s.arrayJob.find(';'));  // "id;cluster"
        if (status != 0 || s.arrayJob.empty()) {
            std::fprintf(stderr, "nsc: error: sbatch failed: %s\n", command.c_str());
            return kExitIo;
        }
    }
    const std::string dependency = s.arrayJob.empty() ? "" : " --dependency=afterok:" + s.arrayJob;
    const std::string mergeCommand = "sbatch --parsable --job-name=" + Quote(name + "-merge") +
                                     dependency + " --output=" + Quote(work + "/logs/merge.log") +
                                     " " + sbatchArgs + " " + Quote(work + "/merge.sh");
    s.mergeJob = Trimmed(Capture(mergeCommand, &status));
    s.mergeJob = s.mergeJob.substr(0, s.mergeJob.find(';'));
    if (status != 0 || s.mergeJob.empty()) {
        std::fprintf(stderr, "nsc: error: sbatch failed: %s\n", mergeCommand.c_str());
        return kExitIo;
    }
    Json record = Json::Object();
    record.Set("array_job", Json::String(s.arrayJob)).Set("merge_job", Json::String(s.mergeJob));
    record.Set("tasks", Json::String(TaskList(tasks)));
    WriteText(work + "/submitted.json", record.Dump() + "\n");
    std::fprintf(stderr, "nsc: farm: submitted %zu tasks as job %s, the merge as job %s\n",
                 tasks.size(), s.arrayJob.empty() ? "-" : s.arrayJob.c_str(), s.mergeJob.c_str());
    return wait ? WaitForSlurm(work, job, s) : kExitOk;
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
