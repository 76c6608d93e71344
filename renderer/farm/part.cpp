#include "renderer/farm/part.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace nsc::farm {

std::string SidecarPathOf(const std::string& image) {
    return image + ".json";
}

std::string DigestOfFiles(const std::vector<std::string>& paths, std::string* error) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](unsigned char c) {
        h ^= c;
        h *= 1099511628211ull;
    };
    for (const std::string& path : paths) {
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            *error = "cannot read '" + path + "' for the scene's digest";
            return "";
        }
        std::ostringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        // Each file's length first, so moving text from one file to the next changes the digest.
        for (int shift = 0; shift < 64; shift += 8)
            mix(static_cast<unsigned char>(s.size() >> shift));
        for (unsigned char c : s) mix(c);
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
    return buf;
}

Json ToJson(const PartInfo& part) {
    Json region = Json::Array({Json::Number(part.region.x0), Json::Number(part.region.y0),
                               Json::Number(part.region.x1), Json::Number(part.region.y1)});
    Json j = Json::Object();
    j.Set("nsc_part", Json::Number(kPartFormat));
    j.Set("scene", Json::String(part.scene));
    j.Set("digest", Json::String(part.digest));
    j.Set("width", Json::Number(part.width));
    j.Set("height", Json::Number(part.height));
    j.Set("region", std::move(region));
    if (part.tileCount > 0)
        j.Set("tile", Json::Array({Json::Number(part.tileIndex), Json::Number(part.tileCount)}));
    j.Set("image", Json::String(part.image));
    if (!part.aov.empty()) j.Set("aov", Json::String(part.aov));
    j.Set("options", part.options);
    return j;
}

namespace {

bool Int(const Json* j, int* out) {
    if (!j || j->kind() != Json::Kind::Number) return false;
    const double d = j->AsNumber();
    if (d != static_cast<double>(static_cast<int>(d))) return false;
    *out = static_cast<int>(d);
    return true;
}

bool Text(const Json* j, std::string* out) {
    if (!j || j->kind() != Json::Kind::String) return false;
    *out = j->AsString();
    return true;
}

}  // namespace

std::optional<PartInfo> ReadPart(const std::string& sidecarPath, std::string* error) {
    std::ifstream in(sidecarPath, std::ios::binary);
    if (!in) {
        *error = "cannot read the part '" + sidecarPath + "'";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::string why;
    const std::optional<Json> j = ParseJson(text.str(), &why);
    if (!j || j->kind() != Json::Kind::Object) {
        *error = sidecarPath + ": not a part's JSON sidecar" + (why.empty() ? "" : ": " + why);
        return std::nullopt;
    }
    PartInfo p;
    int format = 0;
    const Json* region = j->Find("region");
    const bool ok = Int(j->Find("nsc_part"), &format) && Text(j->Find("scene"), &p.scene) &&
                    Text(j->Find("digest"), &p.digest) && Int(j->Find("width"), &p.width) &&
                    Int(j->Find("height"), &p.height) && Text(j->Find("image"), &p.image) &&
                    region && region->kind() == Json::Kind::Array && region->Items().size() == 4 &&
                    Int(&region->Items()[0], &p.region.x0) &&
                    Int(&region->Items()[1], &p.region.y0) &&
                    Int(&region->Items()[2], &p.region.x1) &&
                    Int(&region->Items()[3], &p.region.y1) && j->Find("options");
    if (!ok) {
        *error =
            sidecarPath + ": not a part's JSON sidecar (a member is missing or of the wrong kind)";
        return std::nullopt;
    }
    if (format != kPartFormat) {
        *error = sidecarPath + ": a part of format " + std::to_string(format) +
                 ", this nsc reads " + std::to_string(kPartFormat);
        return std::nullopt;
    }
    if (p.width <= 0 || p.height <= 0 || p.region.x0 < 0 || p.region.y0 < 0 ||
        p.region.x0 >= p.region.x1 || p.region.y0 >= p.region.y1 || p.region.x1 > p.width ||
        p.region.y1 > p.height) {
        *error = sidecarPath + ": its region is no part of its image";
        return std::nullopt;
    }
    if (const Json* tile = j->Find("tile")) {
        if (tile->kind() != Json::Kind::Array || tile->Items().size() != 2 ||
            !Int(&tile->Items()[0], &p.tileIndex) || !Int(&tile->Items()[1], &p.tileCount)) {
            *error = sidecarPath + ": a bad \"tile\"";
            return std::nullopt;
        }
    }
    if (const Json* aov = j->Find("aov")) Text(aov, &p.aov);
    p.options = *j->Find("options");
    return p;
}

}  // namespace nsc::farm
