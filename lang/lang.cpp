// The public entry points: wire the SourceManager, Diagnostics and Evaluator together.
#include "lang/lang.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/diagnostics.h"
#include "lang/evaluator.h"

namespace nsc::lang {

void CollectLights(const ObjNode& node, std::vector<scene::Light>& out);

namespace {

Result Run(std::string text, const std::string& name, const std::string& path,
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
    if (result.errors == 0) result.scene = std::move(ev.Scene());
    return result;
}

}  // namespace

Result EvaluateFile(const std::string& path, const Options& options, const DiagnosticSink& sink) {
    std::error_code ec;
    std::ifstream in;
    if (std::filesystem::is_regular_file(path, ec)) in.open(path, std::ios::binary);
    if (!in.is_open() || !in) {
        sink(Diagnostic{Diagnostic::Severity::Error, path + ": error: cannot open scene file\n"});
        Result r;
        r.errors = 1;
        return r;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return Run(ss.str(), path, path, options, sink);
}

Result EvaluateString(const std::string& text, const std::string& name, const Options& options,
                      const DiagnosticSink& sink) {
    return Run(text, name, "", options, sink);
}

}  // namespace nsc::lang
