// Golden-image regression tests: the engine behind `nsc test`.
//
// Design note. A test folder holds scenes and an optional manifest `nsc-test.txt`, one line per
// scene: `FILE [render options]` (the options of `nsc render`: --width, --height, --spp,
// --nurbs-method, -D, ...; `#` starts a comment). Without a manifest every *.nsc file in the
// folder is a test at the default size. Each render is compared, as 8-bit sRGB, with
// GDIR/<scene>.png through OpenImageIO's ImageBufAlgo::compare and judged as idiff judges:
// fail when more than `failPercent` % of pixels differ by more than `fail`, or any pixel by more
// than `hardFail`.
#pragma once

#include <string>
#include <vector>

namespace nsc::cli {

struct GoldenThresholds {
    double fail = 0.004;        ///< per-channel difference that counts a pixel as failing
    double failPercent = 0.02;  ///< percent of pixels allowed over `fail`
    double hardFail = 0.012;    ///< no pixel may differ by more than this
    double warn = 0.002;
};

struct GoldenCase {
    std::string scene;              ///< path of the scene file
    std::string name;               ///< stem: golden image is <name>.png
    std::vector<std::string> args;  ///< render options from the manifest
    int line = 0;                   ///< manifest line, for messages
};

/// Reads DIR's manifest (or lists its scenes). Throws UsageError for a malformed manifest.
std::vector<GoldenCase> ReadGoldenCases(const std::string& dir);

}  // namespace nsc::cli
