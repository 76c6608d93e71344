#include "renderer/cli/farm_part.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "renderer/farm/part.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli {
namespace {

std::string Absolute(const std::string& path) {
    std::error_code ec;
    const std::filesystem::path a = std::filesystem::absolute(path, ec);
    return (ec ? std::filesystem::path(path) : a).lexically_normal().string();
}

// The words of a part's command line that do not decide its pixels.
bool PerPartWord(const std::string& word, bool* takesValue) {
    static const std::set<std::string> valued = {"--output",  "-o",     "--aov",   "--stats",
                                                 "--threads", "--tile", "--region"};
    static const std::set<std::string> flags = {"--quiet"};
    const std::string name = word.substr(0, word.find('='));
    *takesValue = valued.count(name) && name.size() == word.size();
    return valued.count(name) || flags.count(word) ||
           (word.rfind("-o", 0) == 0 && word.size() > 2 && word[2] != '-');
}

}  // namespace

std::vector<std::string> PartValuedOptions() {
    return {"--region", "--tile"};
}

std::optional<PartPlan> PartPlanFrom(const Arguments& args, const Words& words,
                                     const std::string& scene, int width, int height) {
    const auto regionText = args.Value("--region");
    const auto tileText = args.Value("--tile");
    if (!regionText && !tileText) return std::nullopt;
    if (regionText && tileText) throw UsageError{"options --region and --tile exclude each other"};
    if (scene == "-")
        throw UsageError{
            "a partial render (--region, --tile) needs a scene file, whose digest "
            "its sidecar records, not standard input"};
    PartPlan plan;
    std::string error;
    if (regionText) {
        const std::optional<farm::Region> r = farm::ParseRegion(*regionText, width, height, &error);
        if (!r) throw UsageError{error};
        plan.region = *r;
    } else {
        const auto tile = farm::ParseTile(*tileText, &error);
        if (!tile) throw UsageError{error};
        const std::optional<farm::TileGrid> grid = farm::GridOf(width, height, tile->second);
        if (!grid)
            throw UsageError{"a " + std::to_string(width) + "x" + std::to_string(height) +
                             " image has no split into " + std::to_string(tile->second) +
                             " tiles (every tile needs a pixel)"};
        plan.tileIndex = tile->first;
        plan.tileCount = tile->second;
        plan.region = farm::TileRegion(width, height, *grid, tile->first);
    }
    for (size_t i = 0; i < words.size(); ++i) {
        bool takesValue = false;
        if (PerPartWord(words[i], &takesValue)) {
            if (takesValue) ++i;
            continue;
        }
        if (words[i] == scene) continue;
        plan.words.push_back(words[i]);
    }
    return plan;
}

farm::Json PartOptions(const PartPlan& plan, const render::Options& options, bool aov,
                       bool animated, int frame, double clock) {
    using farm::Json;
    Json words = Json::Array();
    for (const std::string& w : plan.words) words.Push(Json::String(w));
    Json j = Json::Object();
    j.Set("width", Json::Number(options.width));
    j.Set("height", Json::Number(options.height));
    j.Set("spp", Json::Number(options.samplesPerPixel));
    j.Set("aov", Json::Bool(aov));
    if (animated) {
        j.Set("frame", Json::Number(frame));
        j.Set("clock", Json::Number(clock));
    }
    j.Set("arguments", std::move(words));
    return j;
}

image::IoStatus WritePartSidecar(const PartPlan& plan, const std::string& scene,
                                 const std::vector<std::string>& filesRead,
                                 const std::string& output, const std::string& aov, int width,
                                 int height, farm::Json options) {
    farm::PartInfo info;
    info.scene = Absolute(scene);
    std::string error;
    info.digest = farm::DigestOfFiles(filesRead, &error);
    if (info.digest.empty()) return image::IoStatus::Error(error);
    info.options = std::move(options);
    info.width = width;
    info.height = height;
    info.region = plan.region;
    info.tileIndex = plan.tileIndex;
    info.tileCount = plan.tileCount;
    const std::filesystem::path folder = std::filesystem::path(Absolute(output)).parent_path();
    info.image = std::filesystem::path(output).filename().string();
    if (!aov.empty())
        info.aov = std::filesystem::path(Absolute(aov)).lexically_relative(folder).string();
    image::TextOutput out(farm::SidecarPathOf(output));
    out << farm::ToJson(info).Dump() << "\n";
    return out.Commit();
}

}  // namespace nsc::cli
