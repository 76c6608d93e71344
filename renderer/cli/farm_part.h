// nsc render --region / --tile: the part of the frame a render traces, and what it writes (the
// part's pixels and the JSON sidecar of renderer/farm/part.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/cli/arguments.h"
#include "renderer/cli/commands.h"
#include "renderer/farm/json.h"
#include "renderer/farm/tile_split.h"
#include "renderer/image/image_data.h"
#include "renderer/render/render.h"

namespace nsc::cli {

/// \brief A partial render, as the command line asks for it.
struct PartPlan {
    farm::Region region;
    int tileIndex = 0, tileCount = 0;  ///< 0: --region
    /// The command's words that decide the pixels (not -o, --aov, --stats, --threads, --quiet,
    /// --tile, --region, nor the scene): parts must agree on them to be merged.
    std::vector<std::string> words;
};

/// The options render and farm add for partial renders.
std::vector<std::string> PartValuedOptions();

/// --region or --tile of `args` (not both; throws UsageError), or empty for a whole render.
std::optional<PartPlan> PartPlanFrom(const Arguments& args, const Words& words,
                                     const std::string& scene, int width, int height);

/// The options JSON of a part: size, samples, methods, frame and clock, the deciding words.
farm::Json PartOptions(const PartPlan& plan, const render::Options& options, bool aov,
                       bool animated, int frame, double clock);

/// Writes IMAGE.json beside `output`: the scene (made absolute), the digest of `filesRead`.
image::IoStatus WritePartSidecar(const PartPlan& plan, const std::string& scene,
                                 const std::vector<std::string>& filesRead,
                                 const std::string& output, const std::string& aov, int width,
                                 int height, farm::Json options);

}  // namespace nsc::cli
