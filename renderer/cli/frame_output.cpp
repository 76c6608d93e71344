#include "renderer/cli/frame_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "renderer/image/atomic_file.h"

namespace nsc::cli {
namespace {

void AddColour(const render::Image& frame, image::ImageView& view) {
    // The writers read the frame's interleaved RGBA in place (stride 4): a planar copy cost
    // 4 MB of freshly faulted memory and a pass over it at 512x512.
    static const char* kNames[4] = {"R", "G", "B", "A"};
    view.width = frame.width;
    view.height = frame.height;
    if (frame.rgba.size() < static_cast<size_t>(frame.width) * frame.height * 4) {
        view.width = view.height = 0;  // not a frame Render made; nothing to read
        return;
    }
    for (int c = 0; c < 4; ++c) view.channels.push_back({kNames[c], frame.rgba.data() + c, 4});
}

std::string JsonString(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
            continue;
        }
        out += c;
    }
    return out + "\"";
}

}  // namespace

image::ImageView ColourView(const render::Image& frame) {
    image::ImageView view;
    AddColour(frame, view);
    return view;
}

image::ImageView AovView(const render::Image& frame) {
    image::ImageView view;
    AddColour(frame, view);
    for (const auto& [name, data] : frame.aovs) view.channels.push_back({name, data.data()});
    return view;
}

image::IoStatus WriteStatsJson(const std::string& path, const std::string& scenePath,
                               const render::Options& options, int threadsUsed,
                               const render::Stats& stats, const RunTimings& t) {
    std::ostringstream j;
    j.precision(6);
    j << "{\n";
    j << "  \"scene\": " << JsonString(scenePath) << ",\n";
    j << "  \"width\": " << options.width << ",\n  \"height\": " << options.height << ",\n";
    j << "  \"samples_per_pixel\": " << options.samplesPerPixel << ",\n";
    j << "  \"threads\": " << threadsUsed << ",\n";
    j << "  \"camera_method\": " << JsonString(stats.cameraMethod) << ",\n";
    j << "  \"seconds\": {\"parse\": " << t.parse << ", \"evaluate\": " << t.evaluate
      << ", \"build\": " << t.build << ", \"render\": " << t.render << ", \"write\": " << t.write
      << ", \"total\": " << t.total << "},\n";
    j << "  \"rays\": {\"camera\": " << stats.cameraRays << ", \"shadow\": " << stats.shadowRays
      << ", \"reflection\": " << stats.reflectionRays
      << ", \"refraction\": " << stats.refractionRays << "},\n";
    j << "  \"timings\": {";
    const char* sep = "";
    for (const auto& [k, v] : stats.timings) {
        j << sep << JsonString(k) << ": " << v;
        sep = ", ";
    }
    j << "},\n  \"counters\": {";
    sep = "";
    for (const auto& [k, v] : stats.counters) {
        j << sep << JsonString(k) << ": " << v;
        sep = ", ";
    }
    j << "}\n}\n";
    image::TextOutput out(path);
    out << j.str();
    return out.Commit();
}

std::string FramePath(const std::string& path, int frame, int finalFrame) {
    std::filesystem::path p(path);
    int digits = static_cast<int>(std::to_string(std::max(finalFrame, 1)).size());
    char num[32];
    std::snprintf(num, sizeof num, "%0*d", digits, frame);
    std::string name = p.stem().string() + num + p.extension().string();
    return (p.parent_path() / name).string();
}

}  // namespace nsc::cli
