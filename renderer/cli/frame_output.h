// From a rendered frame to files: the image, the AOV file, the stats JSON.
#pragma once

#include <string>

#include "renderer/image/image_data.h"
#include "renderer/render/render.h"

namespace nsc::cli {

/// The colour channels (R G B A) of a frame, as the writers see them: a view into frame's own
/// data, valid while frame lives.
image::ImageView ColourView(const render::Image& frame);

/// Colour plus every AOV channel (a view, as ColourView).
image::ImageView AovView(const render::Image& frame);

/// Phase timings and counters for --stats.
struct RunTimings {
    double parse = 0, evaluate = 0, build = 0, render = 0, write = 0, total = 0;
};

/// Writes the --stats JSON atomically.
image::IoStatus WriteStatsJson(const std::string& path, const std::string& scenePath,
                               const render::Options& options, int threadsUsed,
                               const render::Stats& stats, const RunTimings& timings);

/// "out.png" + frame 7 of 1..120 -> "out007.png" (POV-Ray pads to the final frame's digits).
std::string FramePath(const std::string& path, int frame, int finalFrame);

}  // namespace nsc::cli
