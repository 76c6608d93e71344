// The stability suite's generated random rational cases (`nsc bench --stability --random N`):
// each method's camera rays against the subdivision reference, which no method computes
// (renderer/accuracy/random_patches.h, subdivision_reference.h, reference_compare.h).
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/accuracy/reference_compare.h"
#include "renderer/accuracy/shadow_compare.h"
#include "renderer/scene/description.h"

namespace nsc::cli {

struct RandomMethod {
    std::string name;
    scene::NurbsMethod camera, secondary;
};

struct RandomRow {
    std::string caseName, method;
    accuracy::ReferenceComparison comparison;
    accuracy::ShadowComparison shadows;  ///< the row's secondary method's shadow rays
    long noMapRays = 0;  ///< camera rays seedmap sent to clip for want of a seed map
};

/// Hit points of the exact methods (clip, seedmap) must lie within this × the diagonal of the
/// reference's: clip's parameter tolerance is followed by a Newton polish, seedmap accepts a
/// residual of 1e-9 of the diagonal, which becomes a larger point error where the ray grazes the
/// surface (6.4e-9 seen at 128 x 128), the reference at 1e-12 of the surface's.
inline constexpr double kExactPointTolerance = 1e-7;

/// Renders the cases of seeds 1..count with each method and compares them with the reference.
/// Progress lines go to stderr. With `outDir`, each case is also written as OUTDIR/<name>.nsc
/// (false when that fails); `listLimit` > 0 prints that many failed rays per row as
/// "x,y class". Throws render::RenderError as render::Render does.
bool RunRandomCases(int count, const std::vector<RandomMethod>& methods, int width, int height,
                    int threads, const std::string& outDir, int listLimit,
                    std::vector<RandomRow>* rows);

void PrintRandomTable(const std::vector<RandomRow>& rows, std::FILE* out);
/// The section the stability page appends (tests/bench/make_report.py puts it in
/// docs/evaluation.md).
std::string RandomMarkdown(const std::vector<RandomRow>& rows, int width, int height);
bool WriteRandomCsv(const std::string& path, const std::vector<RandomRow>& rows, int width,
                    int height);

/// What each method must guarantee on these cases (printed as FAIL lines; the count returned):
/// seedmap and clip equal the reference on every ray within kExactPointTolerance; every hit of
/// martin is a root of its ray (Newton converged, perhaps to a farther sheet) and none is a false
/// hit; martin and mesh fail no more often than `allowed` (the recorded rate) gives. Shadow rays:
/// seedmap's and clip's (both clip) agree with the reference on every ray; martin's and mesh's
/// (leaks + false shadows) / shadow rays are held to the recorded row "<case>:shadow".
int CheckRandomRows(const std::vector<RandomRow>& rows,
                    const std::function<std::optional<double>(const std::string& caseName,
                                                              const std::string& method)>& allowed);

}  // namespace nsc::cli
