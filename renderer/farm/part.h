// A part of a render (a tile or a --region) and the JSON sidecar that says where it belongs.
//
// Design note. A part's image holds only its pixels; the sidecar beside it (IMAGE.json) records
// the whole image's size, the part's rectangle, the scene (absolute path), a digest of the scene
// text and every file it included, and the options that decide the pixels. `nsc merge` accepts
// parts only when all of these but the rectangle agree, so tiles of another scene version or
// other options are refused rather than stitched.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/farm/json.h"
#include "renderer/farm/tile_split.h"

namespace nsc::farm {

inline constexpr int kPartFormat = 1;  ///< the sidecar's "nsc_part" version

struct PartInfo {
    std::string scene;   ///< absolute path
    std::string digest;  ///< DigestOfFiles of the scene and its includes
    Json options;        ///< what decides the pixels (size, samples, methods, frame, defines)
    int width = 0, height = 0;
    Region region;
    int tileIndex = 0, tileCount = 0;  ///< 0: a --region, not a --tile
    std::string image, aov;            ///< file names, in the sidecar's folder; aov may be empty
};

/// The sidecar of a part image: "part.png" -> "part.png.json".
std::string SidecarPathOf(const std::string& image);

/// "fnv1a64:HEX" of the files' contents in order (the same text gives the same digest wherever
/// it lies); empty with *error when one cannot be read.
std::string DigestOfFiles(const std::vector<std::string>& paths, std::string* error);

Json ToJson(const PartInfo& part);
/// Reads a sidecar; empty with *error (naming what is missing or wrong).
std::optional<PartInfo> ReadPart(const std::string& sidecarPath, std::string* error);

}  // namespace nsc::farm
