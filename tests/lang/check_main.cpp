// nsc_lang_check: a minimal `nsc check` / `nsc dump` over lang alone, so the language tests
// run without the renderer. Prints #debug and diagnostics to stderr; exit 0, or 65 on errors.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "lang/lang.h"

int main(int argc, char** argv) {
    nsc::lang::Options options;
    options.stdlibDir = NSC_SOURCE_STDLIB_DIR;
    std::string file;
    bool dump = false, json = false, time = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "-I" && i + 1 < argc)
            options.includePaths.push_back(argv[++i]);
        else if (a == "-D" && i + 1 < argc) {
            std::string d = argv[++i];
            auto eq = d.find('=');
            options.defines.emplace_back(d.substr(0, eq),
                                         eq == std::string::npos ? "1" : d.substr(eq + 1));
        } else if (a == "--dump")
            dump = true;
        else if (a == "--json")
            json = true;
        else if (a == "--time")
            time = true;
        else if (a == "--strict")
            options.strict = true;
        else if (a == "--no-warn-unused")
            options.warnUnused = false;
        else if (a == "--clock" && i + 1 < argc)
            options.clock = std::atof(argv[++i]);
        else if (a == "--max-loop-iterations" && i + 1 < argc)
            options.limits.maxLoopIterations = std::atoll(argv[++i]);
        else if (a == "--max-include-depth" && i + 1 < argc)
            options.limits.maxIncludeDepth = std::atoi(argv[++i]);
        else if (a == "--max-macro-depth" && i + 1 < argc)
            options.limits.maxMacroDepth = std::atoi(argv[++i]);
        else
            file = a;
    }
    if (file.empty()) {
        std::fprintf(stderr,
                     "usage: nsc_lang_check SCENE [-I DIR] [-D NAME=VALUE] [--dump [--json]]\n");
        return 64;
    }
    auto t0 = std::chrono::steady_clock::now();
    nsc::lang::Result r = nsc::lang::EvaluateFile(
        file, options, [](const nsc::lang::Diagnostic& d) { std::fputs(d.text.c_str(), stderr); });
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (time)
        std::fprintf(stderr, "time: %.4f s (parse %.4f s, evaluate %.4f s), %zu objects\n", s,
                     r.parseSeconds, r.evaluateSeconds, r.scene ? r.scene->objects.size() : 0);
    if (!r.inputError.empty()) {
        std::fprintf(stderr, "nsc_lang_check: error: cannot read scene '%s': %s\n", file.c_str(),
                     r.inputError.c_str());
        return 74;
    }
    if (r.errors) return 65;
    if (dump) std::fputs(nsc::lang::DumpScene(*r.scene, json).c_str(), stdout);
    return 0;
}
