#include "renderer/cli/scene_options.h"
#include "renderer/render/scene_queries.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>

#include "renderer/cli/exit_codes.h"
#include "renderer/cli/image_scene_queries.h"
#include "renderer/cli/install_paths.h"
#include "renderer/cli/memory_limit.h"
#include "renderer/image/image_read.h"
#include "renderer/render/resident_memory.h"

namespace nsc::cli {
namespace {

std::pair<std::string, std::string> SplitPair(const std::string& option, const std::string& v,
                                              char sep) {
    auto at = v.find(sep);
    // Exactly one separator: "1:2:3" is not a pair (it would fail later as the number "2:3").
    if (at == std::string::npos || at == 0 || at + 1 == v.size() ||
        v.find(sep, at + 1) != std::string::npos)
        throw UsageError{"option " + option + " needs A" + sep + "B, not '" + v + "'"};
    return {v.substr(0, at), v.substr(at + 1)};
}

int ToInt(const std::string& option, const std::string& s) {
    const std::string range = "from " + std::to_string(std::numeric_limits<int>::min()) + " to " +
                              std::to_string(std::numeric_limits<int>::max());
    // The text must be the number alone (strtoll and strtod would skip leading blanks).
    const bool blank = s.empty() || std::isspace(static_cast<unsigned char>(s[0]));
    errno = 0;
    char* end = nullptr;
    long long n = std::strtoll(s.c_str(), &end, 10);
    if (blank || *end != '\0') {
        // A whole number in another notation ("1e3") is read as one, as Arguments::Int does.
        char* dend = nullptr;
        const double d = std::strtod(s.c_str(), &dend);
        if (blank || *dend != '\0' || d != std::floor(d))  // also NaN; inf is out of range
            throw UsageError{"option " + option + " needs whole numbers, not '" + s + "'"};
        if (!(std::fabs(d) < 9e18))
            throw UsageError{"option " + option + " needs whole numbers " + range + ", not '" + s +
                             "'"};
        n = static_cast<long long>(d);
    }
    if (errno == ERANGE || n < std::numeric_limits<int>::min() ||
        n > std::numeric_limits<int>::max())
        throw UsageError{"option " + option + " needs whole numbers " + range + ", not '" + s +
                         "'"};
    return static_cast<int>(n);
}

double ToDouble(const std::string& option, const std::string& s) {
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])) || *end != '\0')
        throw UsageError{"option " + option + " needs numbers, not '" + s + "'"};
    // strtod reads "nan" and "inf", and overflows "1e999" to inf (a value that underflows to 0
    // or a subnormal is still a number).
    if (!std::isfinite(d))
        throw UsageError{"option " + option + " needs finite numbers, not '" + s + "'"};
    return d;
}

}  // namespace

std::vector<std::string> SceneFlagOptions() {
    return {"--strict"};
}

std::vector<std::string> SceneValuedOptions() {
    return {"--include-path",
            "--allow-read",
            "--allow-write",
            "--max-memory",
            "--define",
            "--width",
            "--height",
            "--frames",
            "--frame",
            "--clock",
            "--max-loop-iterations",
            "--max-macro-depth",
            "--max-include-depth",
            "--max-array-size",
            "--max-string-length"};
}

std::map<std::string, std::string> SceneAliases() {
    return {{"-I", "--include-path"}, {"-D", "--define"}, {"-o", "--output"},
            {"-h", "--help"},         {"-W", "--width"},  {"-H", "--height"}};
}

Words TranslatedWords(const Words& words, const CommandOptions& command, CommandLine line) {
    Translation t = TranslatePovray(words, command, line);
    for (const std::string& note : t.notes) std::fprintf(stderr, "nsc: note: %s\n", note.c_str());
    return std::move(t.words);
}

double FramePlan::ClockOf(int frame) const {
    if (finalFrame == initialFrame) return initialClock;
    return initialClock +
           (finalClock - initialClock) * (frame - initialFrame) / double(finalFrame - initialFrame);
}

double FramePlan::ClockDelta() const {
    if (finalFrame == initialFrame) return 0.0;
    return (finalClock - initialClock) / double(finalFrame - initialFrame);
}

FramePlan FramePlanFrom(const Arguments& args) {
    FramePlan plan;
    if (auto v = args.Value("--frames")) {
        auto [a, b] = SplitPair("--frames", *v, ':');
        plan.initialFrame = ToInt("--frames", a);
        plan.finalFrame = ToInt("--frames", b);
        if (plan.finalFrame < plan.initialFrame)
            throw UsageError{"option --frames needs FIRST:LAST with FIRST <= LAST, not '" + *v +
                             "'"};
        // FramePlan subtracts frame numbers in int: LAST - FIRST must be one.
        if (static_cast<long long>(plan.finalFrame) - plan.initialFrame >
            std::numeric_limits<int>::max())
            throw UsageError{"option --frames needs FIRST:LAST at most " +
                             std::to_string(std::numeric_limits<int>::max()) +
                             " frames apart, not '" + *v + "'"};
        plan.animated = true;
        plan.numbered = true;
    }
    plan.firstFrame = plan.initialFrame;
    plan.lastFrame = plan.finalFrame;
    if (auto v = args.Value("--frame")) {
        // N, or FIRST:LAST of the shot (POV-Ray's subset, +SF/+EF).
        int first = 0, last = 0;
        if (v->find(':') == std::string::npos) {
            first = last = ToInt("--frame", *v);
        } else {
            auto [a, b] = SplitPair("--frame", *v, ':');
            first = ToInt("--frame", a);
            last = ToInt("--frame", b);
            if (!args.Has("--frames"))
                throw UsageError{"option --frame FIRST:LAST needs --frames, not '" + *v +
                                 "' alone"};
            if (last < first)
                throw UsageError{"option --frame needs FIRST:LAST with FIRST <= LAST, not '" + *v +
                                 "'"};
        }
        if (!args.Has("--frames")) {
            plan.initialFrame = plan.finalFrame = first;
        } else if (first < plan.initialFrame || last > plan.finalFrame) {
            throw UsageError{"option --frame " + *v + " is outside --frames " +
                             *args.Value("--frames")};
        }
        plan.firstFrame = first;
        plan.lastFrame = last;
        plan.animated = true;
    }
    if (auto v = args.Value("--clock")) {
        auto [a, b] = SplitPair("--clock", *v, ':');
        plan.initialClock = ToDouble("--clock", a);
        plan.finalClock = ToDouble("--clock", b);
        // Each frame's clock is START + (END - START) * fraction: the difference must be finite.
        if (!std::isfinite(plan.finalClock - plan.initialClock))
            throw UsageError{"option --clock needs START:END whose difference is finite, not '" +
                             *v + "'"};
    }
    return plan;
}

lang::Options LangOptionsFrom(const Arguments& args, int width, int height) {
    lang::Options o;
    o.includePaths = args.Values("--include-path");
    static const std::string stdlib = StdlibFolder();
    o.stdlibDir = stdlib;
    o.allowRead = args.Values("--allow-read");
    o.allowWrite = args.Values("--allow-write");
    o.strict = args.Has("--strict");
    o.sceneQueries = [] { return MakeImageLoadingSceneQueries(); };
    if (auto v = args.Value("--max-memory")) {
        auto bytes = ParseByteSize(*v);
        if (!bytes)
            throw UsageError{"option --max-memory needs a size such as 512M or 8G, not '" + *v +
                             "'"};
        // Below what nsc holds before it reads a scene, no scene could run: say so now.
        const double resident = double(render::ProcessResidentBytes());
        if (double(*bytes) < resident + 16.0 * (1 << 20))
            throw UsageError{"option --max-memory " + *v + " is less than nsc needs to run (" +
                             render::FormatMiB(resident) +
                             " in use before the scene, and room "
                             "to read it)"};
        o.limits.maxMemoryBytes = *bytes;
    } else {
        o.limits.maxMemoryBytes = DefaultMemoryBudget();
    }
    for (const std::string& d : args.Values("--define")) {
        auto eq = d.find('=');
        if (eq == 0) throw UsageError{"option -D needs NAME=VALUE, not '" + d + "'"};
        const std::string name = d.substr(0, eq);
        const bool identifier =
            (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
            std::all_of(name.begin(), name.end(), [](char c) {
                return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
            });
        if (!identifier)
            throw UsageError{"option -D needs NAME=VALUE with NAME an identifier, not '" + name +
                             "'"};
        if (eq == std::string::npos)
            o.defines.emplace_back(d, "1");  // -DNAME declares NAME = 1, as POV-Ray's Declare=
        else
            o.defines.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    }
    o.imageWidth = width;
    o.imageHeight = height;
    if (auto n = args.Int("--max-loop-iterations", 1, 2'000'000'000))
        o.limits.maxLoopIterations = *n;
    if (auto n = args.Int("--max-macro-depth", 1, 100000)) o.limits.maxMacroDepth = *n;
    if (auto n = args.Int("--max-include-depth", 1, 10000)) o.limits.maxIncludeDepth = *n;
    if (auto n = args.Int("--max-array-size", 1, 2'000'000'000)) o.limits.maxArraySize = *n;
    if (auto n = args.Int("--max-string-length", 1, 2'000'000'000)) o.limits.maxStringLength = *n;
    return o;
}

void SetFrame(lang::Options& o, const FramePlan& plan, int frame) {
    if (!plan.animated) {
        // POV-Ray 3.7 without animation options: every animation value is 0 (checked against
        // povray: clock_delta too, despite its documentation).
        o.frameNumber = o.initialFrame = o.finalFrame = 0;
        o.clock = o.clockDelta = o.initialClock = o.finalClock = 0.0;
        return;
    }
    o.frameNumber = frame;
    o.initialFrame = plan.initialFrame;
    o.finalFrame = plan.finalFrame;
    o.initialClock = plan.initialClock;
    o.finalClock = plan.finalClock;
    o.clock = plan.ClockOf(frame);
    o.clockDelta = plan.ClockDelta();
}

std::optional<scene::Description> LoadScene(const std::string& path, const lang::Options& options,
                                            lang::Result* out, bool readImages) {
    lang::Result r = lang::EvaluateFile(
        path, options, [](const lang::Diagnostic& d) { std::fputs(d.text.c_str(), stderr); });
    // An unreadable scene file is an I/O error (exit 74), not an error in the scene.
    if (!r.inputError.empty())
        std::fprintf(stderr, "nsc: error: cannot read scene '%s': %s\n", path.c_str(),
                     r.inputError.c_str());
    std::fflush(stderr);
    std::optional<scene::Description> scene = std::move(r.scene);
    r.scene.reset();
    if (scene && readImages) {
        if (const image::IoStatus s = image::LoadSceneImages(*scene); !s.ok) {
            std::fprintf(stderr, "%s\n", s.message.c_str());
            std::fflush(stderr);
            scene.reset();
        }
    }
    if (out) *out = std::move(r);
    return scene;
}

int ReportRenderError(const render::RenderError& e) {
    if (e.overBudget && e.source.file.empty()) {  // the image's size: the command line's
        std::fprintf(stderr, "nsc: error: %s\n", e.message.c_str());
        return kExitUsage;
    }
    if (e.overBudget) {
        std::fprintf(stderr, "%s:%d:%d: error: %s\n", e.source.file.c_str(), e.source.line,
                     e.source.column, e.message.c_str());
        return kExitSceneError;
    }
    std::fprintf(stderr, "nsc: error: %s\n", e.message.c_str());
    return kExitInternal;
}

scene::NurbsMethod ParseMethod(const std::string& option, const std::string& name) {
    if (scene::IsNurbsMethodName(name)) return scene::NurbsMethodNamed(name);
    throw UsageError{"option " + option + " takes " + scene::NurbsMethodList() + ", not '" + name +
                     "'"};
}

}  // namespace nsc::cli
