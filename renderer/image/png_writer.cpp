#include "renderer/image/png_writer.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <vector>

namespace nsc::image {
namespace {

struct PngErrorState {
    std::string message;
};

void OnPngError(png_structp png, png_const_charp msg) {
    auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
    state->message = msg ? msg : "libpng error";
    png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

}  // namespace

IoStatus WritePng8(const std::string& path, int width, int height, const unsigned char* rgb) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return IoStatus::Error("cannot write '" + path + "': " + std::strerror(errno));
    PngErrorState state;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, OnPngError,
                                              OnPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        if (png) png_destroy_write_struct(&png, nullptr);
        std::fclose(f);
        return IoStatus::Error("cannot write '" + path + "': out of memory in libpng");
    }
    std::vector<png_bytep> rows(height);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        std::fclose(f);
        return IoStatus::Error("cannot write '" + path + "': " + state.message);
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    // Speed over size: renders are written often, and level 6 costs several times level 1
    // for a few percent of file size on rendered images.
    png_set_compression_level(png, 3);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_write_info(png, info);
    for (int y = 0; y < height; ++y)
        rows[y] = const_cast<png_bytep>(rgb + static_cast<size_t>(y) * width * 3);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(f) != 0 || std::ferror(f)) {
        int e = errno;
        std::fclose(f);
        return IoStatus::Error("cannot write '" + path + "': " + std::strerror(e));
    }
    if (std::fclose(f) != 0)
        return IoStatus::Error("cannot write '" + path + "': " + std::strerror(errno));
    return IoStatus::Ok();
}

IoStatus WritePng(const std::string& path, const ImageView& view) {
    std::vector<unsigned char> rgb = EncodeSrgb8(view);
    return WritePng8(path, view.width, view.height, rgb.data());
}

}  // namespace nsc::image
