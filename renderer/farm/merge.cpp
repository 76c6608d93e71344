#include "renderer/farm/merge.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "renderer/farm/part.h"
#include "renderer/image/atomic_file.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/image_io.h"
#include "renderer/image/oiio_loader.h"
#include "renderer/image/png_writer.h"

namespace nsc::farm {
namespace {

using Status = MergeOutcome::Status;

MergeOutcome Fail(Status s, std::string message) {
    return {s, std::move(message)};
}

struct LoadedPart {
    std::string sidecar;
    std::string folder;  ///< where its images lie
    PartInfo info;
};

std::string Lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    return s;
}

std::string Extension(const std::string& path) {
    return Lower(std::filesystem::path(path).extension().string());
}

std::string RegionText(const Region& r) {
    return std::to_string(r.x0) + "," + std::to_string(r.y0) + "," + std::to_string(r.x1) + "," +
           std::to_string(r.y1);
}

// Parts that disagree with the first one, or overlap, or leave pixels uncovered.
MergeOutcome CheckParts(const std::vector<LoadedPart>& parts, bool wantAov) {
    const LoadedPart& first = parts.front();
    for (const LoadedPart& p : parts) {
        const PartInfo& a = first.info;
        const PartInfo& b = p.info;
        if (b.scene != a.scene)
            return Fail(Status::PartsDisagree, p.sidecar + ": a part of the scene '" + b.scene +
                                                   "', not of '" + a.scene + "' as " +
                                                   first.sidecar);
        if (b.digest != a.digest)
            return Fail(Status::PartsDisagree,
                        p.sidecar + ": rendered from other scene text (or includes) than " +
                            first.sidecar + " (digest " + b.digest + ", not " + a.digest + ")");
        if (b.width != a.width || b.height != a.height || b.options.Dump() != a.options.Dump())
            return Fail(Status::PartsDisagree, p.sidecar + ": rendered with other options than " +
                                                   first.sidecar + ": " + b.options.Dump() +
                                                   ", not " + a.options.Dump());
        if (wantAov && b.aov.empty())
            return Fail(Status::PartsDisagree, p.sidecar + ": has no AOV file (--aov)");
    }
    for (size_t i = 0; i < parts.size(); ++i)
        for (size_t k = i + 1; k < parts.size(); ++k) {
            if (parts[i].sidecar == parts[k].sidecar)
                return Fail(Status::PartsDisagree, parts[k].sidecar + " is named twice");
            const Region& a = parts[i].info.region;
            const Region& b = parts[k].info.region;
            if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1)
                return Fail(Status::PartsDisagree, parts[k].sidecar + " (" + RegionText(b) +
                                                       ") overlaps " + parts[i].sidecar + " (" +
                                                       RegionText(a) + ")");
        }
    long long covered = 0;
    for (const LoadedPart& p : parts)
        covered += static_cast<long long>(p.info.region.Width()) * p.info.region.Height();
    const long long total = static_cast<long long>(first.info.width) * first.info.height;
    if (covered == total) return {};
    // What is missing: by tile number when the parts are tiles of one split.
    const int count = first.info.tileCount;
    bool oneSplit = count > 0;
    std::set<int> present;
    for (const LoadedPart& p : parts) {
        oneSplit = oneSplit && p.info.tileCount == count;
        present.insert(p.info.tileIndex);
    }
    std::string missing;
    if (oneSplit) {
        const std::optional<TileGrid> grid = GridOf(first.info.width, first.info.height, count);
        for (int t = 1; t <= count; ++t)
            if (!present.count(t)) {
                if (!missing.empty()) missing += ", ";
                missing += std::to_string(t) + "/" + std::to_string(count);
                if (grid)
                    missing +=
                        " (" +
                        RegionText(TileRegion(first.info.width, first.info.height, *grid, t)) + ")";
            }
        return Fail(Status::PartsDisagree, "missing tiles: " + missing);
    }
    return Fail(Status::PartsDisagree, "the parts leave " + std::to_string(total - covered) +
                                           " of the " + std::to_string(total) + " pixels of the " +
                                           std::to_string(first.info.width) + "x" +
                                           std::to_string(first.info.height) + " image uncovered");
}

// The float planes of the whole image, assembled from each part's EXR (`aov`: the AOV files).
MergeOutcome AssembleFloat(const std::vector<LoadedPart>& parts, bool aov,
                           image::ExrPlanes* whole) {
    const int width = parts.front().info.width, height = parts.front().info.height;
    whole->width = width;
    whole->height = height;
    whole->channels.clear();
    for (const LoadedPart& p : parts) {
        const std::string path =
            (std::filesystem::path(p.folder) / (aov ? p.info.aov : p.info.image)).string();
        if (Extension(path) != ".exr")
            return Fail(Status::PartsDisagree,
                        path + ": a float output needs .exr parts (a PNG part keeps 8 bits)");
        image::ExrPlanes planes;
        if (image::IoStatus s = image::ReadExr(path, &planes); !s.ok)
            return Fail(Status::Io, s.message);
        const Region& r = p.info.region;
        if (planes.width != r.Width() || planes.height != r.Height())
            return Fail(Status::PartsDisagree,
                        path + ": " + std::to_string(planes.width) + "x" +
                            std::to_string(planes.height) + " pixels, its sidecar says " +
                            std::to_string(r.Width()) + "x" + std::to_string(r.Height()));
        // A part written with its data window must lie where its sidecar says.
        if ((planes.originX != 0 || planes.originY != 0) &&
            (planes.originX != r.x0 || planes.originY != r.y0))
            return Fail(Status::PartsDisagree,
                        path + ": its data window begins at " + std::to_string(planes.originX) +
                            "," + std::to_string(planes.originY) + ", its sidecar says " +
                            std::to_string(r.x0) + "," + std::to_string(r.y0));
        if (whole->channels.empty())
            for (const auto& [name, values] : planes.channels)
                whole->channels.emplace_back(name,
                                             std::vector<float>(size_t(width) * height, 0.0f));
        if (planes.channels.size() != whole->channels.size())
            return Fail(Status::PartsDisagree, path + ": other channels than the first part's");
        for (size_t c = 0; c < planes.channels.size(); ++c) {
            if (planes.channels[c].first != whole->channels[c].first)
                return Fail(Status::PartsDisagree, path + ": other channels than the first part's");
            const std::vector<float>& from = planes.channels[c].second;
            std::vector<float>& to = whole->channels[c].second;
            for (int y = 0; y < r.Height(); ++y)
                std::copy_n(from.begin() + std::ptrdiff_t(y) * r.Width(), r.Width(),
                            to.begin() + std::ptrdiff_t(r.y0 + y) * width + r.x0);
        }
    }
    return {};
}

MergeOutcome WriteFloat(const image::ExrPlanes& whole, const std::string& path, int threads) {
    image::ImageView view;
    view.width = whole.width;
    view.height = whole.height;
    // Colour first, as the renderer hands them over (OpenEXR stores channels sorted anyway).
    const char* colour[] = {"R", "G", "B", "A"};
    for (const char* name : colour)
        for (const auto& [n, values] : whole.channels)
            if (n == name) view.channels.push_back({n, values.data()});
    for (const auto& [n, values] : whole.channels)
        if (std::find(std::begin(colour), std::end(colour), n) == std::end(colour))
            view.channels.push_back({n, values.data()});
    if (image::IoStatus s = image::WriteImage(path, view, threads); !s.ok)
        return Fail(Status::Io, s.message);
    return {};
}

// PNG parts: their 8-bit codes into the whole image's, written by the same encoder.
MergeOutcome MergePng8(const std::vector<LoadedPart>& parts, const std::string& output,
                       int threads) {
    const image::OiioModule& oiio = image::LoadOiioModule();
    if (!oiio.Loaded()) return Fail(Status::Io, "cannot read PNG parts: " + oiio.error);
    const int width = parts.front().info.width, height = parts.front().info.height;
    std::vector<unsigned char> rgb(size_t(width) * height * 3, 0);
    for (const LoadedPart& p : parts) {
        const std::string path = (std::filesystem::path(p.folder) / p.info.image).string();
        const Region& r = p.info.region;
        NscImageInfo info{};
        char err[1024] = {0};
        if (oiio.read(path.c_str(), &info, nullptr, 0, err, sizeof err) != 0)
            return Fail(Status::Io, "cannot read '" + path + "': " + err);
        if (info.width != r.Width() || info.height != r.Height() || info.bitsPerSample != 8 ||
            info.channels < 3)
            return Fail(Status::PartsDisagree,
                        path + ": not the 8-bit RGB image of " + std::to_string(r.Width()) + "x" +
                            std::to_string(r.Height()) + " its sidecar describes");
        std::vector<float> pixels(size_t(info.width) * info.height * info.channels);
        if (oiio.read(path.c_str(), &info, pixels.data(), static_cast<long long>(pixels.size()),
                      err, sizeof err) != 0)
            return Fail(Status::Io, "cannot read '" + path + "': " + err);
        for (int y = 0; y < r.Height(); ++y)
            for (int x = 0; x < r.Width(); ++x)
                for (int c = 0; c < 3; ++c) {
                    const float v = pixels[(size_t(y) * r.Width() + x) * info.channels + c];
                    rgb[(size_t(r.y0 + y) * width + r.x0 + x) * 3 + c] =
                        static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
                }
    }
    image::AtomicOutput out(output);
    if (image::IoStatus s = out.CheckWritable(); !s.ok) return Fail(Status::Io, s.message);
    if (image::IoStatus s = image::WritePng8(out.TempPath(), width, height, rgb.data(), threads);
        !s.ok)
        return Fail(Status::Io, s.message);
    if (image::IoStatus s = out.Commit(); !s.ok) return Fail(Status::Io, s.message);
    return {};
}

}  // namespace

MergeOutcome MergeParts(const MergeRequest& request) {
    if (request.parts.empty()) return Fail(Status::PartsDisagree, "no parts given");
    std::vector<LoadedPart> parts;
    for (const std::string& given : request.parts) {
        LoadedPart p;
        p.sidecar = Extension(given) == ".json" ? given : SidecarPathOf(given);
        std::string error;
        std::optional<PartInfo> info = ReadPart(p.sidecar, &error);
        if (!info) return Fail(Status::Io, error);
        p.info = std::move(*info);
        const std::filesystem::path folder = std::filesystem::path(p.sidecar).parent_path();
        p.folder = folder.empty() ? std::string(".") : folder.string();
        parts.push_back(std::move(p));
    }
    if (MergeOutcome o = CheckParts(parts, !request.aov.empty()); o.status != Status::Ok) return o;
    // The whole image may not replace a part it is made of.
    for (const LoadedPart& p : parts) {
        image::ProtectInput(p.sidecar, "a part's sidecar");
        image::ProtectInput((std::filesystem::path(p.folder) / p.info.image).string(), "a part");
        if (!p.info.aov.empty())
            image::ProtectInput((std::filesystem::path(p.folder) / p.info.aov).string(), "a part");
    }
    if (!request.aov.empty())
        if (image::IoStatus s = image::CheckOutputPath(request.aov); !s.ok)
            return Fail(Status::Io, s.message);
    if (image::IoStatus s = image::CheckOutputPath(request.output); !s.ok)
        return Fail(Status::Io, s.message);
    bool allPng = true;
    for (const LoadedPart& p : parts) allPng = allPng && Extension(p.info.image) == ".png";
    if (allPng && Extension(request.output) == ".png") {
        if (MergeOutcome o = MergePng8(parts, request.output, request.threads);
            o.status != Status::Ok)
            return o;
    } else {
        image::ExrPlanes whole;
        if (MergeOutcome o = AssembleFloat(parts, false, &whole); o.status != Status::Ok) return o;
        if (MergeOutcome o = WriteFloat(whole, request.output, request.threads);
            o.status != Status::Ok)
            return o;
    }
    if (!request.aov.empty()) {
        image::ExrPlanes whole;
        if (MergeOutcome o = AssembleFloat(parts, true, &whole); o.status != Status::Ok) return o;
        if (MergeOutcome o = WriteFloat(whole, request.aov, request.threads);
            o.status != Status::Ok)
            return o;
    }
    return {};
}

}  // namespace nsc::farm
