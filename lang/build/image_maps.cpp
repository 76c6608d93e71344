// image_map { }, image_pattern { } and bump_map { }: an image file and how it is mapped, as
// POV-Ray 3.7's Parse_Image, Parse_Image_Map, Parse_Image_Pattern and Parse_Bump_Map read them.
//
// Design note. The language finds the file by the #include rules (the search folders and the
// folders a scene may read) and records its resolved path in scene::Description::images, one
// entry per file and decoding; it never reads the pixels (the renderer's loader does, before
// rendering). So a missing or refused file is this block's error, with its place in the scene.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// POV-Ray's image file keywords. `pot` is a height_field's alone ("File type not supported
// here."); `sys` is the platform's format, PNG on Unix.
constexpr std::string_view kFormatWords[] = {"iff", "gif",  "pot",  "sys", "tga", "png", "pgm",
                                             "ppm", "jpeg", "tiff", "bmp", "exr", "hdr"};

bool IsFormatWord(std::string_view w) {
    return std::find(std::begin(kFormatWords), std::end(kFormatWords), w) != std::end(kFormatWords);
}

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// POV-Ray's InferFileTypeFromExt: the format a file name without a keyword is read as; empty
// when the extension is none POV-Ray knows. No extension: the default output type, PNG.
std::string FormatOfExtension(const std::string& name) {
    const std::size_t slash = name.find_last_of('/');
    const std::size_t dot = name.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "png";
    const std::string ext = Lower(name.substr(dot + 1));
    if (ext == "tga" || ext == "png" || ext == "pgm" || ext == "ppm" || ext == "bmp" ||
        ext == "exr" || ext == "hdr" || ext == "gif" || ext == "iff")
        return ext;
    if (ext == "jpg" || ext == "jpeg") return "jpeg";
    if (ext == "tif" || ext == "tiff") return "tiff";
    return {};
}

}  // namespace

bool IsImageFormatWord(std::string_view word) {
    return IsFormatWord(word);
}

std::shared_ptr<scene::ImageFile> RegisterImageFile(Evaluator& ev, const std::string& kw,
                                                    const std::string& name, SourceLoc nameAt,
                                                    std::string format,
                                                    const scene::ImageGamma& gamma,
                                                    int premultiplied) {
    if (format.empty()) {
        format = FormatOfExtension(name);
        if (format.empty())
            ev.Fail(nameAt, kw + ": cannot tell the image type of '" + name +
                                "' from its extension: name it (png, jpeg, tga, ppm, pgm, tiff, "
                                "exr, hdr, gif, iff, bmp) before the file name (POV-Ray: \"Could "
                                "not determine valid image file type from extension.\")");
    }
    const FileRead found = ev.Files().Find(name, ev.FolderOf(nameAt.file), 0);
    if (found.status != FileRead::Status::Ok && found.status != FileRead::Status::TooLarge) {
        std::string message = kw + ": " + FileReadMessage(found, "image file", name, ev.Files());
        if (found.status == FileRead::Status::NotFound) {
            std::string searched;
            for (const std::string& d : ev.Files().SearchFolders(ev.FolderOf(nameAt.file)))
                searched += (searched.empty() ? "" : ", ") + d;
            message += " (searched " + searched + ")";
        }
        ev.Fail(nameAt, message);
    }

    // One entry per file and decoding, shared by every pigment that reads it. The path is made
    // absolute: the image is read later, whatever the working folder is then.
    std::error_code ec;
    std::string path = std::filesystem::absolute(found.path, ec).lexically_normal().string();
    if (ec) path = found.path;
    std::shared_ptr<scene::ImageFile> file;
    for (const std::shared_ptr<scene::ImageFile>& f : ev.scene_.images)
        if (f->path == path && f->format == format && f->gamma == gamma &&
            f->premultiplied == premultiplied)
            file = f;
    if (!file) {
        file = std::make_shared<scene::ImageFile>();
        file->path = path;
        file->name = name;
        file->format = format;
        file->gamma = gamma;
        file->premultiplied = premultiplied;
        file->file = ev.sources_.File(nameAt.file).name;
        file->line = nameAt.line;
        file->column = nameAt.column;
        ev.scene_.images.push_back(file);
    }
    return file;
}

Value Evaluator::BuildImageBlock(Sym keyword, std::vector<Elem>& elems, SourceLoc loc) {
    const std::string& kw = Name(keyword);
    const bool isMap = kw == "image_map", isPattern = kw == "image_pattern";
    const bool isMaterial = kw == "material_map";
    BlockReader r(*this, elems, loc, kw.c_str());

    // The file: an optional format keyword, then its name.
    std::string format;
    if (!r.AtEnd() && r.Peek().isKeyword && IsFormatWord(Name(r.Peek().sym))) {
        const SourceLoc at = r.Peek().loc;
        format = Name(r.Next().sym);
        if (format == "pot")
            Fail(at, kw + ": 'pot' files are height fields' alone (POV-Ray: \"File type not "
                          "supported here.\")");
        if (format == "sys") format = "png";
    } else if (r.PeekKeyword("function")) {
        // `function W, H { ... }`: an image computed by a function.
        Unsupported(r.Peek().loc, kw + "-function",
                    kw + " { function W, H { } } is not supported by nsc: the block is ignored");
        return Value{};
    }
    const SourceLoc nameAt = r.HereLoc();
    const Value& nameValue = r.NextValue("the image file name");
    if (nameValue.kind != ValueKind::String)
        Fail(nameAt,
             kw + ": expected the image file name, a string, got " + KindName(nameValue.kind));
    const std::string name = nameValue.Str();
    // Decoding: image_map decodes as the file says (POV-Ray's GammaCorrect); image_pattern,
    // bump_map and material_map take the values as they are, unless `gamma` is given.
    scene::ImageGamma gamma;
    gamma.kind = isMap ? scene::ImageGamma::Kind::FileDefault : scene::ImageGamma::Kind::None;
    int premultiplied = -1;
    for (;;) {
        if (r.AcceptKeyword("gamma")) {
            const SourceLoc at = r.HereLoc();
            if (r.AcceptKeyword("srgb")) {
                gamma.kind = scene::ImageGamma::Kind::Srgb;
                continue;
            }
            const double g = r.NextFloat("the gamma value");
            if (!(g > 0.0)) Fail(at, kw + ": gamma value must be positive (POV-Ray's message)");
            gamma.kind = scene::ImageGamma::Kind::Power;
            gamma.power = g;
        } else if (r.AcceptKeyword("premultiplied")) {
            premultiplied = r.NextFloat("the premultiplied flag") != 0.0 ? 1 : 0;
        } else {
            break;
        }
    }

    scene::ImageMap map;
    const auto readUv = [&](const char* what) {
        const SourceLoc at = r.HereLoc();
        const glm::dvec2 v = r.NextVec2(what);
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            Fail(at, kw + ": " + what + " is not finite");
        return std::pair{at, v};
    };
    double bumpSize = 0.0;
    bool hasBumpSize = false;
    bool perIndex = false;
    std::vector<scene::TextureMapEntry> materials;  ///< material_map's textures
    while (!r.AtEnd()) {
        const SourceLoc at = r.HereLoc();
        if (isMaterial && r.PeekValue(ValueKind::Texture)) {
            materials.push_back(
                {static_cast<double>(materials.size()),
                 std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref)});
            if (materials.size() > scene::kMaxColorMapEntries)
                Fail(at, "material_map: more than " + std::to_string(scene::kMaxColorMapEntries) +
                             " textures");
        } else if (isMaterial && !materials.empty()) {
            Fail(at, "material_map: its options come before its textures (as POV-Ray reads it)");
        } else if (r.AcceptKeyword("once")) {
            map.once = true;
        } else if (r.AcceptKeyword("interpolate")) {
            const SourceLoc vat = r.HereLoc();
            map.interpolate = static_cast<int>(r.NextFloat("the interpolate value"));
            if (isMap && map.interpolate != 2 && map.interpolate != 3 && map.interpolate != 4)
                Fail(vat,
                     "image_map: interpolate is 2 (bilinear), 3 (bicubic) or 4 "
                     "(normalized distance) (POV-Ray: \"Invalid interpolate value.\")");
        } else if (r.AcceptKeyword("map_type")) {
            const SourceLoc vat = r.HereLoc();
            map.mapType = static_cast<int>(r.NextFloat("the map_type value"));
            if (isMap && map.mapType != 0 && map.mapType != 1 && map.mapType != 2 &&
                map.mapType != 5)
                Fail(vat,
                     "image_map: map_type is 0 (planar), 1 (spherical), 2 (cylindrical) "
                     "or 5 (torus) (POV-Ray: \"Invalid map_type value.\")");
        } else if (!isMaterial && (r.AcceptKeyword("use_color") || r.AcceptKeyword("use_colour"))) {
            map.use = scene::ImageMap::Use::Color;
        } else if (!isMaterial && r.AcceptKeyword("use_index")) {
            map.use = scene::ImageMap::Use::Index;
        } else if (isPattern && r.AcceptKeyword("use_alpha")) {
            map.use = scene::ImageMap::Use::Alpha;
        } else if (!isMap && !isPattern && r.AcceptKeyword("bump_size")) {
            bumpSize = r.NextFloat("the bump_size value");
            hasBumpSize = true;
        } else if (r.AcceptKeyword("repeat")) {
            const auto [vat, v] = readUv("the repeat vector");
            if (v.x <= 0.0 || v.y <= 0.0)
                Fail(vat, kw + ": repeat must be positive (POV-Ray: \"Zero or Negative Image "
                               "Repeat Vector.\")");
            map.repeat = v;
        } else if (r.AcceptKeyword("offset")) {
            map.offset = readUv("the offset vector").second;
        } else if (isMap && (r.PeekKeyword("filter") || r.PeekKeyword("transmit") ||
                             r.PeekKeyword("alpha"))) {
            const bool filter = Name(r.Next().sym) != "transmit";
            if (r.AcceptKeyword("all")) {
                (filter ? map.filterAll : map.transmitAll) =
                    r.NextShadingFloat(filter ? "the filter value" : "the transmit value");
            } else {
                // filter INDEX, VALUE: a palette entry's. nsc reads images through OpenImageIO,
                // which gives no palette.
                const SourceLoc iat = r.HereLoc();
                const double index = r.NextFloat("the palette index");
                r.NextFloat(filter ? "the filter value" : "the transmit value");
                if (index < 0.0)
                    Fail(iat, "image_map: the palette index is negative (POV-Ray: \"" +
                                  std::string(filter ? "FILTER" : "TRANSMIT") +
                                  " color register value out of range.\")");
                perIndex = true;
            }
        } else if (r.PeekKeyword("gamma") || r.PeekKeyword("premultiplied")) {
            Fail(at, kw + ": '" + Name(r.Peek().sym) +
                         "' goes right after the file name, before the other options (as "
                         "POV-Ray reads it)");
        } else {
            r.Unexpected();
        }
    }
    if (perIndex)
        Unsupported(loc, "image_map-palette",
                    "image_map: filter/transmit of one palette index is ignored (nsc reads "
                    "images as colours, without their palette; 'filter all' and 'transmit "
                    "all' work)");

    map.file = RegisterImageFile(*this, kw, name, nameAt, format, gamma, premultiplied);

    if (isMaterial) {
        // A pattern of textures the image picks from (renderer/texture/material_map.h).
        if (materials.empty())
            Fail(loc, "material_map: no textures (POV-Ray: \"texture expected\")");
        scene::Texture t;
        t.textureMap = std::move(materials);
        t.materialMap = std::make_shared<const scene::ImageMap>(map);
        Value v;
        v.kind = ValueKind::Texture;
        v.ref = std::make_shared<const scene::Texture>(std::move(t));
        return v;
    }
    if (!isMap && !isPattern) {
        // A normal whose pattern is the image; normal { } takes it (BuildNormal), keeping its
        // own amount unless bump_size was given here. n = 1 marks the block's value (a
        // declared normal has n = 0), num[0] whether bump_size was given.
        scene::Normal n;
        n.kind = scene::Normal::Kind::BumpMap;
        n.image = map;
        n.amount = static_cast<double>(static_cast<float>(bumpSize));
        Value v;
        v.kind = ValueKind::Normal;
        v.n = 1;
        v.num[0] = hasBumpSize ? 1.0 : 0.0;
        v.ref = std::make_shared<const scene::Normal>(std::move(n));
        return v;
    }
    scene::Pigment p;
    p.kind = isMap ? scene::Pigment::Kind::ImageMap : scene::Pigment::Kind::ImagePattern;
    p.image = map;
    Value v;
    v.kind = ValueKind::Pigment;
    v.ref = std::make_shared<const scene::Pigment>(p);
    return v;
}

}  // namespace nsc::lang
