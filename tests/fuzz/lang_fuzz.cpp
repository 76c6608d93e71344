// libFuzzer target over the whole language front end: lexer, parser and evaluator, through the
// public entry point nsc::lang::EvaluateString.
//
// Design note. The input bytes are a scene file, evaluated with the fuzz targets' small limits
// (fuzz_options.h). Includes can only reach the stdlib (no -I paths, no NSC_INCLUDE_PATH).
// Diagnostics are formatted (that code is fuzzed too) and dropped. A successful scene is also
// dumped, which walks every object.
#include <cstddef>
#include <cstdint>
#include <string>

#include "lang/lang.h"
#include "tests/fuzz/fuzz_options.h"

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
