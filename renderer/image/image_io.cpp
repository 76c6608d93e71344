#include "renderer/image/image_io.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "renderer/image/atomic_file.h"
#include "renderer/image/exr_writer.h"
#include "renderer/image/oiio_loader.h"
#include "renderer/image/png_writer.h"

namespace nsc::image {
namespace {

std::string LowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext;
}

IoStatus WriteThroughOiio(const std::string& path, const ImageView& view) {
    const OiioModule& oiio = LoadOiioModule();
    if (!oiio.Loaded()) return IoStatus::Error(oiio.error);
    const Channel* a = view.Find("A");
    const int channels = a ? 4 : 3;
    const char* names[4] = {"R", "G", "B", "A"};
    const size_t n = static_cast<size_t>(view.width) * view.height;
    std::vector<float> interleaved(n * channels);
    for (int c = 0; c < channels; ++c) {
        const Channel* src = view.Find(names[c]);
        for (size_t i = 0; i < n; ++i) interleaved[i * channels + c] = src ? src->At(i) : 0.0f;
    }
    char err[1024] = {0};
    if (oiio.write(path.c_str(), view.width, view.height, channels, interleaved.data(), 1, err,
                   sizeof err) != 0)
        return IoStatus::Error(err);
    return IoStatus::Ok();
}

}  // namespace

std::span<const BuiltinFormat> BuiltinFormats() {
    static constexpr BuiltinFormat kFormats[] = {
        {".png",
         [](const std::string& path, const ImageView& view, int threads) {
             return WritePng(path, view, threads);
         },
         false, "8-bit sRGB colour and alpha"},
        {".exr",
         [](const std::string& path, const ImageView& view, int) { return WriteExr(path, view); },
         true, "linear float, every channel (the AOVs too)"},
    };
    return kFormats;
}

const BuiltinFormat* BuiltinFormatOf(const std::string& path) {
    const std::string ext = LowerExtension(path);
    for (const BuiltinFormat& f : BuiltinFormats())
        if (ext == f.extension) return &f;
    return nullptr;
}

IoStatus CheckOutputPath(const std::string& path) {
    if (LowerExtension(path).empty())
        return IoStatus::Error("cannot write '" + path +
                               "': no extension to choose the format by (.png, .exr, ...)");
    return CheckWritable(path);
}

IoStatus WriteImage(const std::string& path, const ImageView& view, int threads) {
    AtomicOutput out(path);
    if (IoStatus s = out.CheckWritable(); !s.ok) return s;
    IoStatus s;
    if (const BuiltinFormat* format = BuiltinFormatOf(path))
        s = format->write(out.TempPath(), view, threads);
    else
        s = WriteThroughOiio(out.TempPath(), view);
    if (!s.ok) {
        // Messages name the temporary; the user asked for the target.
        std::string m = s.message;
        for (size_t at; (at = m.find(out.TempPath())) != std::string::npos;)
            m.replace(at, out.TempPath().size(), path);
        return IoStatus::Error(m);
    }
    return out.Commit();
}

}  // namespace nsc::image
