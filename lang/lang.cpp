// The public entry points: wire the SourceManager, Diagnostics and Evaluator together.
#include "lang/lang.h"

#include <chrono>

#include "lang/build/shape_table.h"
#include "lang/diagnostics.h"
#include "lang/eval/evaluator.h"
#include "lang/io/file_access.h"
#include "lang/stack_guard.h"

namespace nsc::lang {

void CollectLights(const ObjNode& node, std::vector<scene::Light>& out);

namespace {

Result RunHere(std::string text, const std::string& name, const std::string& path,
               const Options& options, const DiagnosticSink& sink) {
    Result result;
    SourceManager sources;
    Diagnostics diags(sources, sink);
    auto t0 = std::chrono::steady_clock::now();
    int file = sources.Add(name, path, std::move(text), SourceLoc{});
    Evaluator ev(options, sources, diags);
    bool definesOk = true;
    for (const auto& [defName, defValue] : options.defines)
        definesOk = ev.Define(defName, defValue) && definesOk;
    if (definesOk) ev.RunFile(file);
    diags.DropPartialDebugLine();
    auto t1 = std::chrono::steady_clock::now();
    result.errors = diags.ErrorCount();
    result.warnings = diags.WarningCount();
    result.parseSeconds = ev.parseSeconds;
    result.evaluateSeconds = std::chrono::duration<double>(t1 - t0).count() - ev.parseSeconds;
    if (result.errors == 0) {
        ev.FinishAtmosphere();
        ev.FinishGamma();
        result.scene = std::move(ev.Scene());
    }
    for (int i = 0; i < sources.Count(); ++i)
        if (!sources.File(i).path.empty()) result.filesRead.push_back(sources.File(i).path);
    return result;
}

// The scene's nesting decides how deep parsing and evaluation recurse: they run on a stack of
// their own (stack_guard.h).
Result Run(std::string text, const std::string& name, const std::string& path,
           const Options& options, const DiagnosticSink& sink) {
    Result result;
    RunOnLanguageStack([&] { result = RunHere(std::move(text), name, path, options, sink); });
    return result;
}

}  // namespace

Result EvaluateFile(const std::string& path, const Options& options, const DiagnosticSink& sink) {
    // A FIFO nobody writes to gets this long to start; a pipe from a program has its writer.
    constexpr double kFifoWaitSeconds = 5.0;
    FileRead input = ReadSceneInput(path, static_cast<std::size_t>(options.limits.maxFileBytes),
                                    kFifoWaitSeconds);
    if (input.status != FileRead::Status::Ok) {
        Result r;
        r.inputError = input.status == FileRead::Status::NotRegular
                           ? "it is " + input.reason + ", not a regular file"
                           : input.reason;
        return r;
    }
    // Standard input has no folder of its own: its includes are found from the working folder.
    if (path == "-") return Run(std::move(input.text), "<stdin>", "", options, sink);
    return Run(std::move(input.text), path, path, options, sink);
}

Result EvaluateString(const std::string& text, const std::string& name, const Options& options,
                      const DiagnosticSink& sink) {
    return Run(text, name, "", options, sink);
}

std::vector<std::string_view> ShapeKeywords() {
    std::vector<std::string_view> keywords;
    for (const ShapeKind& kind : ShapeKinds()) keywords.push_back(kind.keyword);
    return keywords;
}

}  // namespace nsc::lang
