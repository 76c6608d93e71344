#include "renderer/image/image_read.h"

#include <memory>
#include <string>
#include <vector>

#include "renderer/image/image_decode.h"
#include "renderer/image/oiio_loader.h"
#include "renderer/image/png_palette.h"

namespace nsc::image {

namespace {

std::string Where(const scene::ImageFile& f) {
    return f.file + ":" + std::to_string(f.line) + ":" + std::to_string(f.column) + ": error: ";
}

IoStatus LoadOne(const OiioModule& oiio, scene::ImageFile& file) {
    char err[1024] = {0};
    NscImageInfo info{};
    auto fail = [&file](const std::string& why) {
        return IoStatus::Error(Where(file) + "cannot read image '" + file.name + "': " + why);
    };
    if (oiio.read(file.path.c_str(), &info, nullptr, 0, err, sizeof err) != 0) return fail(err);
    const long long pixels = static_cast<long long>(info.width) * info.height;
    if (pixels > kMaxImagePixels)
        return fail(std::to_string(info.width) + "x" + std::to_string(info.height) +
                    " pixels, more than nsc's limit of " + std::to_string(kMaxImagePixels));
    std::vector<float> stored(static_cast<std::size_t>(pixels) * info.channels);
    if (oiio.read(file.path.c_str(), &info, stored.data(), static_cast<long long>(stored.size()),
                  err, sizeof err) != 0)
        return fail(err);
    scene::ImagePixels decoded = DecodePixels(file, info, stored.data());
    // OpenImageIO expands a palette to colours; POV-Ray also keeps the indices.
    PaletteIndices palette;
    if (ReadPngPaletteIndices(file.path, &palette) && palette.width == decoded.width &&
        palette.height == decoded.height)
        decoded.paletteIndex = std::move(palette.index);
    file.pixels = std::make_shared<const scene::ImagePixels>(std::move(decoded));
    return IoStatus::Ok();
}

}  // namespace

IoStatus LoadSceneImages(scene::Description& scene) {
    if (scene.images.empty()) return IoStatus::Ok();
    const OiioModule& oiio = LoadOiioModule();
    if (!oiio.Loaded()) {
        const scene::ImageFile& first = *scene.images.front();
        return IoStatus::Error(Where(first) + "cannot read image '" + first.name +
                               "': " + oiio.error);
    }
    for (const std::shared_ptr<scene::ImageFile>& f : scene.images) {
        if (f->pixels) continue;
        if (IoStatus s = LoadOne(oiio, *f); !s.ok) return s;
    }
    return IoStatus::Ok();
}

}  // namespace nsc::image
