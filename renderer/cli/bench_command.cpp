// nsc bench: speed against accuracy. Each scene is rendered with each method across a sweep of
// that method's own accuracy parameter, N runs per setting, and every setting is compared with
// one reference per scene (renderer/accuracy/accuracy.h).
//
// Design note. Every run records the per-pixel hits (render::Options::pixelHits), so each run
// times the camera rays alone (the hit pass through the pixel centres, "trace") beside the full
// render; the hit pass is then taken out of the render time. The first run's hits are the ones
// compared. One parameter is varied at a time, the others stay at the method's defaults, so a
// curve per method and parameter is a line through the default. Timings are medians over the
// runs (with min and max): the machine is shared, one run is noise.
#include <malloc.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "renderer/accuracy/accuracy.h"
#include "renderer/cli/bench_charts.h"
#include "renderer/cli/bench_stability.h"
#include "renderer/cli/commands.h"
#include "renderer/cli/exit_codes.h"
#include "renderer/cli/scene_options.h"
#include "renderer/image/atomic_file.h"
#include "renderer/methods/nurbs_method.h"
#include "renderer/render/render.h"

namespace nsc::cli {
namespace {

namespace fs = std::filesystem;

/// \brief One point of a sweep: a method with one parameter changed from its defaults.
struct Setting {
    std::string method, parameter;
    scene::NurbsMethod kind = scene::NurbsMethod::SeedMap;
    double value = 0;
    bool isDefault = false;
    render::MethodParameters parameters;
};

/// One parameter `nsc bench` sweeps: how it is set, its default (MethodParameters'), and its
/// sweeps coarse to fine. A method without rows is measured at its one setting.
struct SweptParameter {
    std::string_view method, name;
    void (*set)(render::MethodParameters& p, double value);
    double (*get)(const render::MethodParameters& p);
    std::vector<double> sweep, quickSweep;
};

using P = render::MethodParameters;
const std::vector<SweptParameter>& SweptParameterTable() {
    static const std::vector<SweptParameter> table = {
        {"seedmap",
         "density",
         [](P& p, double v) { p.seedmapTolerancePixels = v; },
         [](const P& p) { return p.seedmapTolerancePixels; },
         {8, 4, 2, 1, 0.5, 0.25},
         {1}},
        // "tolerance" scales both of Newton's acceptance bounds (relative to the diagonal, and
        // to the pixel footprint) by the same factor, keeping the ratio of their defaults: the
        // footprint bound alone would otherwise take over at fine settings.
        {"seedmap",
         "tolerance",
         [](P& p, double v) {
             p.seedmapRelativeTolerance = v;
             p.seedmapFootprintFraction =
                 v * (P{}.seedmapFootprintFraction / P{}.seedmapRelativeTolerance);
         },
         [](const P& p) { return p.seedmapRelativeTolerance; },
         {1e-3, 1e-5, 1e-7, 1e-9, 1e-11},
         {}},
        {"seedmap",
         "iterations",
         [](P& p, double v) { p.seedmapMaxIterations = int(v); },
         [](const P& p) { return double(p.seedmapMaxIterations); },
         {1, 2, 3, 5, 10, 20},
         {2}},
        {"martin",
         "flatness",
         [](P& p, double v) { p.martinFlatness = v; },
         [](const P& p) { return p.martinFlatness; },
         {0.125, 0.25, 0.5, 1, 2, 4, 8},
         {1}},
        {"clip",
         "tolerance",
         [](P& p, double v) { p.clipParamTolerance = v; },
         [](const P& p) { return p.clipParamTolerance; },
         {1e-2, 1e-3, 1e-5, 1e-7, 1e-9},
         {1e-7}},
        {"mesh",
         "segments",
         [](P& p, double v) { p.meshSegmentsPerSpan = int(v); },
         [](const P& p) { return double(p.meshSegmentsPerSpan); },
         {1, 2, 4, 8, 16, 32, 64},
         {2, 16}},
    };
    return table;
}

const SweptParameter* FindSwept(const std::string& method, const std::string& parameter) {
    for (const SweptParameter& row : SweptParameterTable())
        if (row.method == method && row.name == parameter) return &row;
    return nullptr;
}

/// The parameters a method sweeps and their default values.
std::vector<std::pair<std::string, double>> SweptParameters(const std::string& method) {
    std::vector<std::pair<std::string, double>> out;
    for (const SweptParameter& row : SweptParameterTable())
        if (row.method == method) out.emplace_back(std::string(row.name), row.get(P{}));
    return out;
}

void Apply(const std::string& method, const std::string& parameter, double value, P* p) {
    if (const SweptParameter* row = FindSwept(method, parameter)) row->set(*p, value);
}

/// The default sweep of one parameter, coarse to fine (`quick`: fewer points).
std::vector<double> DefaultValues(const std::string& method, const std::string& parameter,
                                  bool quick) {
    const SweptParameter* row = FindSwept(method, parameter);
    if (!row) return {};
    return quick ? row->quickSweep : row->sweep;
}

scene::NurbsMethod KindOf(const std::string& method) {
    return ParseMethod("--methods", method);
}

/// --sweep METHOD:PARAMETER=V1,V2,... (replaces that method's whole sweep).
struct SweepOverride {
    std::string method, parameter;
    std::vector<double> values;
};

SweepOverride ParseSweep(const std::string& text) {
    const auto colon = text.find(':'), eq = text.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
        throw UsageError{"option --sweep takes METHOD:PARAMETER=V1,V2,..., not '" + text + "'"};
    SweepOverride s{text.substr(0, colon), text.substr(colon + 1, eq - colon - 1), {}};
    KindOf(s.method);
    bool known = false;
    for (const auto& [name, value] : SweptParameters(s.method))
        known = known || name == s.parameter;
    if (!known) {
        std::string names;
        for (const auto& [name, value] : SweptParameters(s.method))
            names += (names.empty() ? "" : ", ") + name;
        throw UsageError{"option --sweep: " + s.method + " has no parameter '" + s.parameter +
                         "' (it has " + names + ")"};
    }
    std::stringstream list(text.substr(eq + 1));
    std::string item;
    while (std::getline(list, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(v) || v <= 0)
            throw UsageError{"option --sweep: '" + item + "' is not a positive number"};
        s.values.push_back(v);
    }
    if (s.values.empty()) throw UsageError{"option --sweep: no values in '" + text + "'"};
    return s;
}

std::vector<Setting> SettingsFor(const std::string& method, bool quick, bool defaultsOnly,
                                 const std::vector<SweepOverride>& overrides) {
    std::vector<Setting> out;
    auto add = [&](const std::string& parameter, double value) {
        Setting s;
        s.method = method;
        s.kind = KindOf(method);
        s.parameter = parameter;
        s.value = value;
        Apply(method, parameter, value, &s.parameters);
        for (const auto& [name, def] : SweptParameters(method))
            if (name == parameter) s.isDefault = std::abs(value - def) <= 1e-12 * std::abs(def);
        // The default setting is measured once, whichever parameter's sweep it belongs to.
        for (const Setting& o : out)
            if (s.isDefault && o.isDefault) return;
        out.push_back(s);
    };
    bool overridden = false;
    for (const SweepOverride& o : overrides) {
        if (o.method != method) continue;
        overridden = true;
        for (double v : o.values) add(o.parameter, v);
    }
    if (overridden) return out;
    const auto params = SweptParameters(method);
    if (params.empty()) {  // nothing to sweep: the method's one setting
        Setting only;
        only.method = method;
        only.kind = KindOf(method);
        only.parameter = "default";
        only.isDefault = true;
        return {only};
    }
    add(params.front().first, params.front().second);  // the default first
    if (defaultsOnly) return out;
    for (const auto& [name, def] : params)
        for (double v : DefaultValues(method, name, quick)) add(name, v);
    return out;
}

// ---- the machine ----

std::string Trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

std::string LoadAverage() {
    std::ifstream f("/proc/loadavg");
    std::string a, b, c;
    f >> a >> b >> c;
    return a + " " + b + " " + c;
}

Machine DescribeMachine() {
    Machine m;
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);)
        if (line.rfind("model name", 0) == 0) {
            m.cpu = Trim(line.substr(line.find(':') + 2));
            break;
        }
    std::ifstream mem("/proc/meminfo");
    std::string key;
    double kb = 0;
    if (mem >> key >> kb) m.memoryGb = kb / 1048576.0;
    m.nproc = static_cast<int>(std::thread::hardware_concurrency());
    std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    m.date = buf;
    m.loadBefore = LoadAverage();
    return m;
}

/// Resets the process's peak resident set (Linux: "5" to clear_refs) to what is resident now,
/// so each setting's peak is its own plus what the process holds anyway (the scene, the
/// reference); returns false where that is not possible (the peak then only grows).
bool ResetPeakRss() {
    malloc_trim(0);  // hand freed memory back first, or it stays resident and counted
    std::ofstream f("/proc/self/clear_refs");
    if (!f) return false;
    f << "5";
    return static_cast<bool>(f);
}

double PeakRssMb() {
    std::ifstream f("/proc/self/status");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
    return 0;
}

// ---- measuring ----

Spread SpreadOf(std::vector<double> v) {
    Spread s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.min = v.front(), s.max = v.back();
    const size_t n = v.size();
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return s;
}

double Timing(const render::Stats& stats, const std::string& name) {
    auto it = stats.timings.find(name);
    return it == stats.timings.end() ? 0.0 : it->second;
}

BenchRow Measure(const std::string& sceneName, const scene::Description& scene, const Setting& s,
                 const render::Options& base, int runs, const accuracy::Capture* reference,
                 double diagonal, scene::NurbsMethod secondary) {
    BenchRow row;
    row.scene = sceneName, row.method = s.method, row.parameter = s.parameter;
    row.value = s.value, row.isDefault = s.isDefault;
    row.width = base.width, row.height = base.height, row.runs = runs;
    render::Options o = base;
    o.cameraMethod = s.kind;
    o.secondaryMethod = secondary != scene::NurbsMethod::Default ? secondary : s.kind;
    o.methodParameters = &s.parameters;
    std::vector<double> total, build, cameraBuild, render, trace, shade;
    std::map<std::string, std::vector<double>> phases;
    ResetPeakRss();
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        accuracy::Capture capture = accuracy::RenderWithHits(scene, o);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const render::Stats& st = capture.stats;
        // Without an OpenGL context the seed map hands every ray to clip: its rows would
        // measure clip under seedmap's name.
        if (s.kind == scene::NurbsMethod::SeedMap && st.counters.count("seedmap.nomap"))
            throw render::RenderError{
                "seedmap built no seed map (" +
                (st.warnings.empty() ? std::string("no warning") : st.warnings[0]) +
                "): its rows would be clip's"};
        const int threads =
            int(st.counters.count("render.threads") ? st.counters.at("render.threads") : 1);
        row.threads = threads;
        // The hit pass runs inside the render threads: its CPU time over the threads is its
        // share of the render's wall time.
        const double hitPass = Timing(st, "render.pixel_hits_cpu") / std::max(1, threads);
        const double renderOnly = std::max(0.0, st.renderSeconds - hitPass);
        total.push_back(std::max(0.0, wall - hitPass));
        build.push_back(st.buildSeconds);
        cameraBuild.push_back(Timing(st, "build.camera_method"));
        render.push_back(renderOnly);
        trace.push_back(hitPass);
        shade.push_back(std::max(0.0, renderOnly - hitPass));
        for (const auto& [k, v] : st.timings)
            if (k.rfind("build.", 0) != 0 && k.rfind("render.", 0) != 0) phases[k].push_back(v);
        if (r == 0) {
            row.nurbsInstances = long(st.counters.count("render.nurbs_instances")
                                          ? st.counters.at("render.nurbs_instances")
                                          : 0);
            for (const render::PixelHit& h : capture.hits)
                if (h.objectIndex >= 0 && h.method != render::MethodId::None) ++row.nurbsPixels;
            for (const auto& [k, v] : st.counters)
                if (k.rfind("render.", 0) != 0) row.counters[k] = double(v);
            if (reference) {
                row.accuracy = accuracy::Compare(*reference, capture, diagonal);
                row.haveAccuracy = true;
            }
        }
    }
    row.peakRssMb = PeakRssMb();
    row.total = SpreadOf(total), row.build = SpreadOf(build),
    row.cameraBuild = SpreadOf(cameraBuild);
    row.render = SpreadOf(render), row.trace = SpreadOf(trace), row.shade = SpreadOf(shade);
    for (auto& [k, v] : phases) row.phases[k] = SpreadOf(v).median;
    return row;
}

// ---- output ----

std::string Num(double v) {
    if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string JsonNum(double v) {
    return std::isfinite(v) ? Num(v) : "null";
}

std::string JsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else
            out += c;
    }
    return out + "\"";
}

/// The columns of results.csv and the fields of each results.json row, in one list.
std::vector<std::pair<std::string, std::string>> Fields(const BenchRow& r, const Machine& m) {
    const accuracy::Accuracy& a = r.accuracy;
    auto acc = [&](double v) { return r.haveAccuracy ? Num(v) : std::string(); };
    auto counter = [&](const char* k) {
        auto it = r.counters.find(k);
        return it == r.counters.end() ? std::string() : Num(it->second);
    };
    auto phase = [&](const char* k) {
        auto it = r.phases.find(k);
        return it == r.phases.end() ? std::string() : Num(it->second);
    };
    return {
        {"scene", r.scene},
        {"method", r.method},
        {"parameter", r.parameter},
        {"value", Num(r.value)},
        {"default", r.isDefault ? "1" : "0"},
        {"width", std::to_string(r.width)},
        {"height", std::to_string(r.height)},
        {"threads", std::to_string(r.threads)},
        {"runs", std::to_string(r.runs)},
        {"nurbs_instances", std::to_string(r.nurbsInstances)},
        {"nurbs_px", std::to_string(r.nurbsPixels)},
        {"total_s_median", Num(r.total.median)},
        {"total_s_min", Num(r.total.min)},
        {"total_s_max", Num(r.total.max)},
        {"build_s_median", Num(r.build.median)},
        {"camera_build_s_median", Num(r.cameraBuild.median)},
        {"camera_build_s_min", Num(r.cameraBuild.min)},
        {"camera_build_s_max", Num(r.cameraBuild.max)},
        {"seedmap_gl_load_s", phase("seedmap.gl_load")},
        {"seedmap_gl_context_s", phase("seedmap.gl_context")},
        {"seedmap_tessellate_s", phase("seedmap.tessellate")},
        {"seedmap_raster_s", phase("seedmap.raster")},
        {"martin_build_s", phase("martin.build")},
        {"mesh_build_s", phase("mesh.build")},
        {"render_s_median", Num(r.render.median)},
        {"render_s_min", Num(r.render.min)},
        {"render_s_max", Num(r.render.max)},
        {"trace_s_median", Num(r.trace.median)},
        {"trace_s_min", Num(r.trace.min)},
        {"trace_s_max", Num(r.trace.max)},
        {"shade_s_median", Num(r.shade.median)},
        {"camera_cost_s", Num(r.CameraCost())},
        {"peak_rss_mb", Num(r.peakRssMb)},
        {"reference_nurbs_px", acc(double(a.referenceNurbs))},
        {"test_nurbs_px", acc(double(a.testNurbs))},
        {"agree_px", acc(double(a.agree))},
        {"holes_px", acc(double(a.holes))},
        {"false_hits_px", acc(double(a.falseHits))},
        {"wrong_roots_px", acc(double(a.wrongRoots))},
        {"failure_rate", acc(a.FailureRate())},
        {"pixel_error_p99", acc(a.pixelErrorP99)},
        {"point_error_median", acc(a.pointErrorMedian)},
        {"point_error_p99", acc(a.pointErrorP99)},
        {"point_error_max", acc(a.pointErrorMax)},
        {"within_1e-6", acc(a.withinOneMillionth)},
        {"normal_error_median_deg", acc(a.normalErrorMedianDeg)},
        {"normal_error_p99_deg", acc(a.normalErrorP99Deg)},
        {"normal_error_max_deg", acc(a.normalErrorMaxDeg)},
        {"rmse", acc(a.rmse)},
        {"psnr_db", acc(a.psnr)},
        {"seedmap_fallbacks", counter("seedmap.fallbacks")},
        {"seedmap_failures", counter("seedmap.failures")},
        {"pareto", r.pareto ? "1" : "0"},
        {"cpu", m.cpu},
        {"nproc", std::to_string(m.nproc)},
        {"load_average", m.loadBefore},
        {"date", m.date},
    };
}

bool IsTextField(const std::string& name) {
    return name == "scene" || name == "method" || name == "parameter" || name == "cpu" ||
           name == "load_average" || name == "date";
}

std::string CsvCell(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

bool WriteCsv(const std::string& path, const std::vector<BenchRow>& rows, const Machine& m) {
    image::TextOutput f(path);
    bool first = true;
    for (const BenchRow& r : rows) {
        const auto fields = Fields(r, m);
        if (first) {
            for (size_t i = 0; i < fields.size(); ++i) f << (i ? "," : "") << fields[i].first;
            f << "\n";
            first = false;
        }
        for (size_t i = 0; i < fields.size(); ++i) f << (i ? "," : "") << CsvCell(fields[i].second);
        f << "\n";
    }
    return f.Commit().ok;
}

struct SceneInfo {
    std::string name, path;
    double diagonal = 0, referenceSeconds = 0;
    long referencePolishFailed = 0;
    std::string warmupSeconds;  ///< "method seconds, ..." of the untimed first renders
};

bool WriteJson(const std::string& path, const std::vector<BenchRow>& rows, const Machine& m,
               const std::vector<SceneInfo>& scenes, const std::string& command) {
    image::TextOutput f(path);
    f << "{\n  \"machine\": {\"cpu\": " << JsonString(m.cpu) << ", \"nproc\": " << m.nproc
      << ", \"memory_gb\": " << JsonNum(m.memoryGb)
      << ", \"load_average_before\": " << JsonString(m.loadBefore)
      << ", \"load_average_after\": " << JsonString(m.loadAfter)
      << "},\n  \"date\": " << JsonString(m.date) << ",\n  \"command\": " << JsonString(command)
      << ",\n  \"scenes\": [";
    for (size_t i = 0; i < scenes.size(); ++i)
        f << (i ? ",\n    " : "\n    ") << "{\"scene\": " << JsonString(scenes[i].name)
          << ", \"path\": " << JsonString(scenes[i].path)
          << ", \"nurbs_diagonal\": " << JsonNum(scenes[i].diagonal)
          << ", \"reference_s\": " << JsonNum(scenes[i].referenceSeconds)
          << ", \"reference_polish_failed\": " << scenes[i].referencePolishFailed
          << ", \"warmup_s\": " << JsonString(scenes[i].warmupSeconds) << "}";
    f << "\n  ],\n  \"rows\": [";
    for (size_t i = 0; i < rows.size(); ++i) {
        f << (i ? ",\n    {" : "\n    {");
        const auto fields = Fields(rows[i], m);
        bool firstField = true;
        for (const auto& [k, v] : fields) {
            if (k == "cpu" || k == "nproc" || k == "date") continue;  // in "machine" / "date"
            f << (firstField ? "" : ", ") << JsonString(k) << ": ";
            firstField = false;
            if (IsTextField(k))
                f << JsonString(v);
            else if (v.empty() || v == "inf" || v == "-inf" || v == "nan")
                f << "null";
            else
                f << v;
        }
        f << "}";
    }
    f << "\n  ]\n}\n";
    return f.Commit().ok;
}

std::string SceneName(const std::string& path) {
    return fs::path(path).stem().string();
}

}  // namespace

namespace {

/// What `nsc bench` was asked for on its command line.
struct BenchRequest {
    std::vector<std::string> sceneFiles, methods;
    std::vector<SweepOverride> overrides;
    std::string outDir;
    render::Options base;
    int runs = 3;
    bool quick = false, defaultsOnly = false, accuracy = true;
    scene::NurbsMethod secondary = scene::NurbsMethod::Default;
    lang::Options langOptions;
};

/// Reads the options into `req`; an exit code when the command ends here (--help, usage).
std::optional<int> ParseBenchRequest(const Words& words, BenchRequest& req) {
    try {
        std::vector<std::string> valued = SceneValuedOptions();
        valued.insert(valued.end(), {"--methods", "--runs", "--output", "--threads", "--sweep",
                                     "--secondary-method"});
        Arguments a(words, valued, {"--help", "--quick", "--defaults-only", "--no-accuracy"},
                    SceneAliases());
        if (a.Has("--help")) {
            for (const Command& c : AllCommands())
                if (std::string(c.name) == "bench") std::printf("usage: nsc %s\n", c.usage);
            return kExitOk;
        }
        req.sceneFiles = a.Positionals();
        if (req.sceneFiles.empty()) throw UsageError{"no scene file given"};
        auto out = a.Value("--output");
        if (!out) throw UsageError{"no output directory given (-o DIR)"};
        req.outDir = *out;
        req.quick = a.Has("--quick");
        req.defaultsOnly = a.Has("--defaults-only");
        req.accuracy = !a.Has("--no-accuracy");
        req.runs = a.Int("--runs", 1, 1000).value_or(req.quick ? 1 : 3);
        req.base.width = a.Int("--width", 1, 16384).value_or(req.quick ? 64 : 512);
        req.base.height = a.Int("--height", 1, 16384).value_or(req.quick ? 64 : 512);
        req.base.threads = a.Int("--threads", 1, 1024).value_or(1);
        if (auto m = a.Value("--secondary-method"))
            req.secondary = ParseMethod("--secondary-method", *m);
        if (auto list = a.Value("--methods")) {
            std::stringstream ss(*list);
            for (std::string item; std::getline(ss, item, ',');) {
                KindOf(item);
                req.methods.push_back(item);
            }
            if (req.methods.empty()) throw UsageError{"option --methods: empty list"};
        } else {
            for (const scene::NurbsMethodName& m : scene::kNurbsMethodNames)
                req.methods.push_back(m.name);
        }
        for (const std::string& s : a.Values("--sweep")) req.overrides.push_back(ParseSweep(s));
        for (const SweepOverride& o : req.overrides)
            if (std::find(req.methods.begin(), req.methods.end(), o.method) == req.methods.end())
                throw UsageError{"option --sweep names " + o.method +
                                 ", which --methods leaves out"};
        req.langOptions = LangOptionsFrom(a, req.base.width, req.base.height);
        FramePlan plan = FramePlanFrom(a);
        SetFrame(req.langOptions, plan, plan.firstFrame);
    } catch (const UsageError& e) {
        return UsageFailure("bench", e.message);
    }
    return std::nullopt;
}

// One untimed render first: loading libOSMesa and llvmpipe (seedmap, ~0.4 s here) happens once
// per process and would otherwise land on the first setting.
void WarmUp(const BenchRequest& req, const scene::Description& scene, const std::string& method,
            SceneInfo& info) {
    render::Options warm = req.base;
    warm.cameraMethod = KindOf(method);
    warm.secondaryMethod =
        req.secondary != scene::NurbsMethod::Default ? req.secondary : warm.cameraMethod;
    const auto t0 = std::chrono::steady_clock::now();
    render::Render(scene, warm);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (info.warmupSeconds.empty())
        info.warmupSeconds = method + " " + Num(s);
    else
        info.warmupSeconds += ", " + method + " " + Num(s);
}

void PrintRow(const std::string& method, const Setting& s, const BenchRow& row) {
    std::fprintf(stderr, "  %-8s %-10s %-8s camera %.4f s (build %.4f + trace %.4f)  total %.4f s",
                 method.c_str(), s.parameter.c_str(), Num(s.value).c_str(), row.CameraCost(),
                 row.cameraBuild.median, row.trace.median, row.total.median);
    if (row.haveAccuracy)
        std::fprintf(stderr, "  failures %.3g  p99 error %.3g", row.accuracy.FailureRate(),
                     row.accuracy.pixelErrorP99);
    std::fprintf(stderr, "\n");
}

/// Every method's settings on one scene, against its reference; an exit code on failure.
std::optional<int> BenchScene(const BenchRequest& req, const std::string& path,
                              std::vector<BenchRow>& rows, std::vector<SceneInfo>& infos) {
    lang::Result result;
    std::optional<scene::Description> scene = LoadScene(path, req.langOptions, &result);
    if (!scene) return result.errors > 0 ? kExitSceneError : kExitIo;
    SceneInfo info;
    info.name = SceneName(path), info.path = path;
    info.diagonal = accuracy::NurbsDiagonal(*scene);
    std::fprintf(stderr, "bench: %s (%dx%d, %d thread%s)\n", info.name.c_str(), req.base.width,
                 req.base.height, req.base.threads, req.base.threads == 1 ? "" : "s");
    try {
        std::optional<accuracy::Capture> reference;
        if (req.accuracy) {
            const auto t0 = std::chrono::steady_clock::now();
            reference = accuracy::RenderReference(*scene, req.base);
            info.referenceSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            info.referencePolishFailed = long(reference->stats.counters["reference.polish_failed"]);
            std::fprintf(stderr, "  reference: %.3f s, %ld pixel(s) not polished\n",
                         info.referenceSeconds, info.referencePolishFailed);
        }
        for (const std::string& method : req.methods) {
            WarmUp(req, *scene, method, info);
            for (const Setting& s :
                 SettingsFor(method, req.quick, req.defaultsOnly, req.overrides)) {
                BenchRow row =
                    Measure(info.name, *scene, s, req.base, req.runs,
                            reference ? &*reference : nullptr, info.diagonal, req.secondary);
                PrintRow(method, s, row);
                rows.push_back(std::move(row));
            }
        }
    } catch (const render::RenderError& e) {
        std::fprintf(stderr, "nsc: error: %s: %s\n", path.c_str(), e.message.c_str());
        return kExitInternal;
    }
    infos.push_back(info);
    return std::nullopt;
}

int WriteBenchResults(const BenchRequest& req, const Words& words,
                      const std::vector<BenchRow>& rows, const Machine& machine,
                      const std::vector<SceneInfo>& infos) {
    std::string command = "nsc bench";
    for (const std::string& w : words) command += " " + w;
    const std::string csv = (fs::path(req.outDir) / "results.csv").string();
    const std::string json = (fs::path(req.outDir) / "results.json").string();
    if (!WriteCsv(csv, rows, machine) || !WriteJson(json, rows, machine, infos, command)) {
        std::fprintf(stderr, "nsc: error: cannot write the results in %s\n", req.outDir.c_str());
        return kExitIo;
    }
    std::printf("%s\n%s\n", csv.c_str(), json.c_str());
    if (req.accuracy) {
        bool skipped = false;
        for (const std::string& png : WriteCharts(req.outDir, rows, machine, &skipped))
            std::printf("%s\n", png.c_str());
        if (skipped)
            std::fprintf(stderr,
                         "bench: gnuplot not found: charts skipped (scripts in %s/charts)\n",
                         req.outDir.c_str());
    }
    return kExitOk;
}

}  // namespace

int RunBench(const Words& words) {
    for (const std::string& w : words)
        if (w == "--stability") return RunBenchStability(words);
    BenchRequest req;
    if (std::optional<int> exit = ParseBenchRequest(words, req)) return *exit;

    std::error_code ec;
    fs::create_directories(req.outDir, ec);
    if (ec) {
        std::fprintf(stderr, "nsc: error: cannot create %s: %s\n", req.outDir.c_str(),
                     ec.message().c_str());
        return kExitIo;
    }
    Machine machine = DescribeMachine();
    std::vector<BenchRow> rows;
    std::vector<SceneInfo> infos;
    // Results, charts and their data may not replace a scene (a link in the output folder).
    for (const std::string& path : req.sceneFiles)
        image::ProtectInput(path, "a scene of the bench");
    for (const std::string& path : req.sceneFiles)
        if (std::optional<int> exit = BenchScene(req, path, rows, infos)) return *exit;
    machine.loadAfter = LoadAverage();
    if (req.accuracy) MarkPareto(rows);
    return WriteBenchResults(req, words, rows, machine, infos);
}

}  // namespace nsc::cli
