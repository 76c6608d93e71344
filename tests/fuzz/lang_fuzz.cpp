// libFuzzer target over the whole language front end: lexer, parser and evaluator, through the
// public entry point nsc::lang::EvaluateString.
//
// Design note. The input bytes are a scene file. Limits are set far below the defaults so that
// no input can run long or allocate much: a finding is then a real crash, sanitizer report or
// a runaway the limits fail to catch, never merely a big-but-legal scene. Includes can only
// reach the stdlib (no -I paths, no NSC_INCLUDE_PATH). Diagnostics are formatted (that code is
// fuzzed too) and dropped. A successful scene is also dumped, which walks every object.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lang/lang.h"

namespace {

nsc::lang::Options FuzzOptions() {
    nsc::lang::Options o;
    o.useEnvironmentIncludePath = false;
    o.imageWidth = 64;
    o.imageHeight = 48;
    o.limits.maxLoopIterations = 2000;
    o.limits.maxMacroDepth = 40;
    o.limits.maxIncludeDepth = 8;
    o.limits.maxArraySize = 1 << 16;
    o.limits.maxStringLength = 1 << 16;
    o.limits.maxObjects = 20000;
    return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const nsc::lang::Options options = FuzzOptions();
    std::string text(reinterpret_cast<const char*>(data), size);
    std::size_t diagnosticBytes = 0;
    nsc::lang::Result r = nsc::lang::EvaluateString(
        text, "fuzz.nsc", options,
        [&](const nsc::lang::Diagnostic& d) { diagnosticBytes += d.text.size(); });
    if (r.scene) {
        std::string dump = nsc::lang::DumpScene(*r.scene, false);
        std::string json = nsc::lang::DumpScene(*r.scene, true);
        diagnosticBytes += dump.size() + json.size();
    }
    // Errors must be counted when there is no scene, and never be negative.
    if (r.errors < 0 || r.warnings < 0 || (!r.scene && r.errors == 0)) __builtin_trap();
    return 0;
}
