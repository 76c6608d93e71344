#include "renderer/cli/farm_job.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "renderer/cli/exit_codes.h"
#include "renderer/cli/frame_output.h"
#include "renderer/farm/part.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli::farmjob {

namespace fs = std::filesystem;
using farm::Json;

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

std::string Trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
    return s;
}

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

}  // namespace nsc::cli::farmjob
